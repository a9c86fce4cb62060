//! Logging through the master's `fmi2CallbackLogger`, with the categories of
//! modelDescription.xml filtered by `fmi2SetDebugLogging`. Every message is formatted
//! in Rust and passed as `"%s"` (never as the callback's format); warnings and errors
//! always reach the master unless their category is switched off, debug messages only
//! while debug logging is on. The rules: `docs/FMI.md`, section "Logging".

use std::ffi::{CStr, CString};

use crate::ffi::{
    fmi2CallbackFunctions, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Status, fmi2Warning,
};
use crate::model::{Log, LogLevel};
use crate::variables::LogCategory;

/// Turns any text into a C string, replacing interior NUL bytes (a C string cannot hold
/// them) by U+FFFD.
pub fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

/// The status categories, in the order of [`Logger::status_on`].
const STATUS_CATEGORIES: [(&str, fmi2Status); 4] = [
    ("logStatusWarning", fmi2Warning),
    ("logStatusDiscard", fmi2Discard),
    ("logStatusError", fmi2Error),
    ("logStatusFatal", fmi2Fatal),
];

/// The logging half of an instance: the master's callback, the instance name and the
/// category switches.
#[derive(Debug)]
pub struct Logger {
    callbacks: Option<fmi2CallbackFunctions>,
    instance_name: CString,
    /// Every declared category with its debug switch (status categories included;
    /// their switch here is unused, see `status_on`).
    categories: Vec<(CString, bool)>,
    debug_on: bool,
    /// Switches of warning, discard, error and fatal messages.
    status_on: [bool; 4],
}

impl Logger {
    /// `callbacks` is a copy of the master's struct (`None` if it passed NULL).
    pub fn new(
        callbacks: Option<fmi2CallbackFunctions>,
        instance_name: &str,
        categories: &[LogCategory],
        logging_on: bool,
    ) -> Self {
        Self {
            callbacks,
            instance_name: c_string(instance_name),
            categories: categories
                .iter()
                .map(|c| (c_string(&c.name), logging_on))
                .collect(),
            debug_on: logging_on,
            status_on: [true; 4],
        }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// Whether a message of this status and category would reach the callback.
    pub fn enabled(&self, status: fmi2Status, category: &str) -> bool {
        if let Some(i) = STATUS_CATEGORIES.iter().position(|(_, s)| *s == status) {
            return self.status_on[i];
        }
        self.debug_on
            && self
                .categories
                .iter()
                .any(|(name, on)| *on && name.as_bytes() == category.as_bytes())
    }

    /// Sends one message to the callback if it is enabled.
    pub fn log(&self, status: fmi2Status, category: &str, message: &str) {
        if !self.enabled(status, category) {
            return;
        }
        let Some(callbacks) = self.callbacks else {
            return;
        };
        let Some(logger) = callbacks.logger else {
            return;
        };
        let category = c_string(category);
        let message = c_string(message);
        // SAFETY: the master promised a valid logger for the instance's lifetime; all
        // pointers are NUL-terminated strings alive for the duration of the call, and
        // the format "%s" consumes exactly the one vararg passed.
        unsafe {
            logger(
                callbacks.componentEnvironment,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }

    /// `fmi2SetDebugLogging` with the categories already read from C. Refuses an
    /// unknown category (naming it and the declared ones) without changing anything.
    pub fn set_debug_logging(&mut self, on: bool, names: &[&CStr]) -> Result<(), String> {
        for name in names {
            let known = name.to_bytes() == b"logAll"
                || self.categories.iter().any(|(c, _)| c.as_c_str() == *name);
            if !known {
                let declared: Vec<&str> = self
                    .categories
                    .iter()
                    .map(|(c, _)| c.to_str().unwrap_or("?"))
                    .collect();
                return Err(format!(
                    "unknown log category \"{}\" (declared: {})",
                    name.to_string_lossy(),
                    declared.join(", ")
                ));
            }
        }
        let all = names.is_empty() || names.iter().any(|n| n.to_bytes() == b"logAll");
        let named = |c: &CStr| all || names.contains(&c);
        if on {
            self.debug_on = true;
            for (c, sw) in &mut self.categories {
                *sw = named(c.as_c_str());
            }
        } else if names.is_empty() {
            self.debug_on = false;
        } else {
            for (c, sw) in &mut self.categories {
                if named(c.as_c_str()) {
                    *sw = false;
                }
            }
        }
        // Status messages: switched only where named (logAll names them all); the
        // bare `fmi2SetDebugLogging(c, fmi2True, 0, NULL)` switches them back on.
        for (i, (name, _)) in STATUS_CATEGORIES.iter().enumerate() {
            let explicitly = names
                .iter()
                .any(|n| n.to_bytes() == b"logAll" || n.to_bytes() == name.as_bytes());
            if explicitly || (on && names.is_empty()) {
                self.status_on[i] = on;
            }
        }
        Ok(())
    }
}

/// The [`Log`] a model writes into during one entry point; remembers whether the model
/// warned, so that the entry point returns `fmi2Warning`.
pub struct ModelLog<'a> {
    pub logger: &'a Logger,
    pub function: &'static str,
    pub warned: bool,
}

impl Log for ModelLog<'_> {
    fn log(&mut self, level: LogLevel, category: &'static str, message: &str) {
        let status = match level {
            LogLevel::Info => crate::ffi::fmi2OK,
            LogLevel::Warning => {
                self.warned = true;
                fmi2Warning
            }
        };
        self.logger
            .log(status, category, &format!("{}: {message}", self.function));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::fmi2OK;

    fn cats() -> Vec<LogCategory> {
        [
            "logEvents",
            "logStatusError",
            "logStatusDiscard",
            "logSolver",
        ]
        .iter()
        .map(|n| LogCategory {
            name: n.to_string(),
            description: String::new(),
        })
        .collect()
    }

    #[test]
    fn status_messages_logged_even_with_logging_off() {
        let l = Logger::new(None, "a", &cats(), false);
        assert!(l.enabled(fmi2Error, "logStatusError"));
        assert!(l.enabled(fmi2Discard, "logStatusDiscard"));
        assert!(!l.enabled(fmi2OK, "logEvents"));
    }

    #[test]
    fn categories_select_exactly_the_named_ones() {
        let mut l = Logger::new(None, "a", &cats(), true);
        l.set_debug_logging(true, &[c"logSolver"]).unwrap();
        assert!(l.enabled(fmi2OK, "logSolver"));
        assert!(!l.enabled(fmi2OK, "logEvents"));
        assert!(l.enabled(fmi2Error, "logStatusError"));
        l.set_debug_logging(false, &[c"logStatusError"]).unwrap();
        assert!(!l.enabled(fmi2Error, "logStatusError"));
        assert!(l.enabled(fmi2Discard, "logStatusDiscard"));
        assert!(l.set_debug_logging(true, &[c"nonsense"]).is_err());
        l.set_debug_logging(true, &[]).unwrap();
        assert!(l.enabled(fmi2OK, "logEvents"));
        assert!(l.enabled(fmi2Error, "logStatusError"));
        l.set_debug_logging(false, &[]).unwrap();
        assert!(!l.enabled(fmi2OK, "logSolver"));
        assert!(l.enabled(fmi2Error, "logStatusError"));
        l.set_debug_logging(false, &[c"logAll"]).unwrap();
        assert!(!l.enabled(fmi2Error, "logStatusError"));
    }
}
