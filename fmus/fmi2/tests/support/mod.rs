//! Test support: a capturing logger (the variadic C function of logger.c, with a sink
//! per instance reached through componentEnvironment) and a thin driver over the
//! exported C functions of the fixture model.
#![allow(dead_code)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

use castfmu_fmi2::ffi::*;
use castfmu_fmi2::Fmi2Model;

use crate::cooling::{self, Cooling};

/// One message as the master received it.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    /// The format string the FMU passed (must always be "%s").
    pub format: String,
    /// The message after vsnprintf.
    pub message: String,
}

extern "C" {
    /// tests/support/logger.c
    fn castfmu_test_logger(
        environment: fmi2ComponentEnvironment,
        instance_name: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        format: fmi2String,
        ...
    );
}

type Sink = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const c_char,
);

#[repr(C)]
struct Environment {
    sink: Sink,
    context: *mut c_void,
}

unsafe fn lossy(p: *const c_char) -> String {
    if p.is_null() {
        "(null)".into()
    } else {
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

unsafe extern "C" fn sink(
    context: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    let records = unsafe { &*(context as *const Mutex<Vec<Record>>) };
    let record = unsafe {
        Record {
            instance: lossy(instance),
            status: status as fmi2Status,
            category: lossy(category),
            format: lossy(format),
            message: lossy(message),
        }
    };
    records.lock().unwrap().push(record);
}

/// The master side of logging: owns the records and the environment they are reached by.
pub struct Capture {
    env: Box<Environment>,
    records: Box<Mutex<Vec<Record>>>,
}

impl Capture {
    pub fn new() -> Self {
        let records = Box::new(Mutex::new(Vec::new()));
        let env = Box::new(Environment {
            sink,
            context: &*records as *const Mutex<Vec<Record>> as *mut c_void,
        });
        Self { env, records }
    }

    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            logger: Some(castfmu_test_logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*self.env as *const Environment as *mut c_void,
        }
    }

    pub fn records(&self) -> Vec<Record> {
        self.records.lock().unwrap().clone()
    }

    pub fn clear(&self) {
        self.records.lock().unwrap().clear();
    }

    /// The last record whose message contains `needle`, or a panic listing them all.
    pub fn find(&self, needle: &str) -> Record {
        let records = self.records();
        records
            .iter()
            .rev()
            .find(|r| r.message.contains(needle))
            .cloned()
            .unwrap_or_else(|| panic!("no log message contains {needle:?}; got {records:#?}"))
    }

    pub fn has(&self, needle: &str) -> bool {
        self.records().iter().any(|r| r.message.contains(needle))
    }
}

pub fn guid() -> CString {
    CString::new(castfmu_fmi2::guid(Cooling::model_info())).unwrap()
}

/// An instance of the fixture through the exported C functions.
pub struct Fmu {
    pub c: fmi2Component,
    pub log: Capture,
    callbacks: Box<fmi2CallbackFunctions>,
}

impl Fmu {
    pub fn try_new(name: &str, guid: &CStr, logging_on: bool) -> Result<Self, Capture> {
        let log = Capture::new();
        let callbacks = Box::new(log.callbacks());
        let name = CString::new(name).unwrap();
        let c = unsafe {
            cooling::fmi2Instantiate(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                c"file:///tmp".as_ptr(),
                &*callbacks,
                fmi2False,
                logging_on as fmi2Boolean,
            )
        };
        if c.is_null() {
            Err(log)
        } else {
            Ok(Self { c, log, callbacks })
        }
    }

    pub fn new(name: &str) -> Self {
        Self::try_new(name, &guid(), true)
            .unwrap_or_else(|log| panic!("instantiate failed: {:?}", log.records()))
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            cooling::fmi2SetupExperiment(
                self.c,
                fmi2False,
                0.0,
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn enter(&self) -> fmi2Status {
        unsafe { cooling::fmi2EnterInitializationMode(self.c) }
    }

    pub fn exit(&self) -> fmi2Status {
        unsafe { cooling::fmi2ExitInitializationMode(self.c) }
    }

    /// Setup at t = 0, enter and exit initialization, all OK.
    pub fn initialized(name: &str) -> Self {
        let f = Self::new(name);
        assert_eq!(f.setup(0.0, None), fmi2OK);
        assert_eq!(f.enter(), fmi2OK);
        assert_eq!(f.exit(), fmi2OK);
        f
    }

    pub fn set_real(&self, vr: u32, value: f64) -> fmi2Status {
        unsafe { cooling::fmi2SetReal(self.c, &vr, 1, &value) }
    }

    pub fn get_real(&self, vr: u32) -> (fmi2Status, f64) {
        let mut v = f64::NAN;
        let s = unsafe { cooling::fmi2GetReal(self.c, &vr, 1, &mut v) };
        (s, v)
    }

    pub fn real(&self, vr: u32) -> f64 {
        let (s, v) = self.get_real(vr);
        assert_eq!(s, fmi2OK, "{:#?}", self.log.records());
        v
    }

    pub fn set_integer(&self, vr: u32, value: i32) -> fmi2Status {
        unsafe { cooling::fmi2SetInteger(self.c, &vr, 1, &value) }
    }

    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { cooling::fmi2DoStep(self.c, t, h, fmi2True) }
    }

    pub fn terminate(&self) -> fmi2Status {
        unsafe { cooling::fmi2Terminate(self.c) }
    }

    pub fn reset(&self) -> fmi2Status {
        unsafe { cooling::fmi2Reset(self.c) }
    }

    /// Steps from `t` by `h`, `n` times, asserting OK; returns the temperatures.
    pub fn run(&self, t: f64, h: f64, n: usize) -> Vec<f64> {
        (0..n)
            .map(|i| {
                assert_eq!(
                    self.do_step(t + i as f64 * h, h),
                    fmi2OK,
                    "{:#?}",
                    self.log.records()
                );
                self.real(cooling::vr::T)
            })
            .collect()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { cooling::fmi2FreeInstance(self.c) };
        let _ = &self.callbacks;
    }
}
