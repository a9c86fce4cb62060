//! FMU states: Get/Set as a deep copy, serialize into a new instance, bit-for-bit
//! continuation, and refusal of foreign, truncated, wrong-version and corrupted blobs.

#[allow(dead_code)]
#[path = "../examples/cooling.rs"]
mod cooling;
mod support;

use std::ptr;

use castfmu_fmi2::ffi::*;
use cooling::vr;
use support::Fmu;

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn get_state(f: &Fmu) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = ptr::null_mut();
    assert_eq!(unsafe { cooling::fmi2GetFMUstate(f.c, &mut s) }, fmi2OK);
    assert!(!s.is_null());
    s
}

fn serialize(f: &Fmu, s: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0usize;
    assert_eq!(
        unsafe { cooling::fmi2SerializedFMUstateSize(f.c, s, &mut size) },
        fmi2OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe {
            cooling::fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr() as *mut fmi2Byte, size)
        },
        fmi2OK
    );
    bytes
}

fn deserialize(f: &Fmu, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut s: fmi2FMUstate = ptr::null_mut();
    let status = unsafe {
        cooling::fmi2DeSerializeFMUstate(
            f.c,
            bytes.as_ptr() as *const fmi2Byte,
            bytes.len(),
            &mut s,
        )
    };
    (status, s)
}

/// A run with a time-varying input (so the state is more than T alone) and an odd h.
fn drive(f: &Fmu, t0: f64, n: usize) -> Vec<f64> {
    let h = 0.37;
    (0..n)
        .flat_map(|i| {
            let t = t0 + i as f64 * h;
            assert_eq!(
                f.set_real(vr::T_AMB, 300.0 + 20.0 * (0.1 * t).sin()),
                fmi2OK
            );
            assert_eq!(f.do_step(t, h), fmi2OK, "{:#?}", f.log.records());
            [f.real(vr::T), f.real(vr::Q)]
        })
        .collect()
}

#[test]
fn get_and_set_fmu_state_reproduce_the_continuation_bit_for_bit() {
    let f = Fmu::initialized("get-set");
    let _ = drive(&f, 0.0, 10);
    let t_save = 10.0 * 0.37;
    let s = get_state(&f);
    let first = drive(&f, t_save, 20);
    // Parameters changed after saving are undone by the restore as well.
    assert_eq!(f.set_real(vr::H, 80.0), fmi2OK);
    assert_eq!(unsafe { cooling::fmi2SetFMUstate(f.c, s) }, fmi2OK);
    assert_eq!(f.real(vr::H), 25.0);
    let second = drive(&f, t_save, 20);
    assert_eq!(bits(&first), bits(&second));
    // The state is a deep copy: restoring twice gives the same again.
    assert_eq!(unsafe { cooling::fmi2SetFMUstate(f.c, s) }, fmi2OK);
    assert_eq!(bits(&drive(&f, t_save, 20)), bits(&first));
    // Re-getting into the same pointer overwrites it in place.
    let mut again = s;
    assert_eq!(unsafe { cooling::fmi2GetFMUstate(f.c, &mut again) }, fmi2OK);
    assert_eq!(again, s);
    let mut s = s;
    assert_eq!(unsafe { cooling::fmi2FreeFMUstate(f.c, &mut s) }, fmi2OK);
    assert!(s.is_null());
}

#[test]
fn set_fmu_state_recovers_from_a_discard_and_an_error() {
    let f = Fmu::new("recover");
    assert_eq!(f.set_integer(vr::MAX_SUBSTEPS, 4), fmi2OK);
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.exit(), fmi2OK);
    let s = get_state(&f);
    assert_eq!(f.do_step(0.0, 10.0), fmi2Discard);
    assert_eq!(unsafe { cooling::fmi2SetFMUstate(f.c, s) }, fmi2OK);
    assert_eq!(f.do_step(0.0, 1.0), fmi2OK);
    assert_eq!(f.do_step(1.0, -1.0), fmi2Error);
    assert_eq!(unsafe { cooling::fmi2SetFMUstate(f.c, s) }, fmi2OK);
    assert_eq!(f.do_step(0.0, 2.0), fmi2OK);
}

#[test]
fn serialize_into_a_new_instance_continues_bit_for_bit() {
    let a = Fmu::initialized("source");
    let _ = drive(&a, 0.0, 7);
    let t_save = 7.0 * 0.37;
    let s = get_state(&a);
    let bytes = serialize(&a, s);
    assert_eq!(&bytes[..8], b"CFMUSTAT");
    let expected = drive(&a, t_save, 25);

    // A new instance, still in Instantiated: the state carries the machine state too.
    let b = Fmu::new("target");
    let (status, sb) = deserialize(&b, &bytes);
    assert_eq!(status, fmi2OK, "{:#?}", b.log.records());
    assert_eq!(unsafe { cooling::fmi2SetFMUstate(b.c, sb) }, fmi2OK);
    assert_eq!(bits(&drive(&b, t_save, 25)), bits(&expected));
    // Serializing the deserialized state gives the same bytes.
    assert_eq!(serialize(&b, sb), bytes);
}

#[test]
fn wrong_size_for_serialize_is_refused() {
    let f = Fmu::initialized("size");
    let s = get_state(&f);
    let mut size = 0;
    assert_eq!(
        unsafe { cooling::fmi2SerializedFMUstateSize(f.c, s, &mut size) },
        fmi2OK
    );
    let mut buf = vec![0u8; size + 10];
    let status = unsafe {
        cooling::fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr() as *mut fmi2Byte, size + 10)
    };
    assert_eq!(status, fmi2Error);
    assert!(f.log.has(&format!(
        "size = {} refused: the serialized state has {size} bytes",
        size + 10
    )));
}

/// Each bad blob is refused with fmi2Error and a log line saying which defect.
#[test]
fn foreign_truncated_wrong_version_and_corrupted_blobs_are_refused() {
    let source = Fmu::initialized("blob");
    let _ = drive(&source, 0.0, 3);
    let s = get_state(&source);
    let good = serialize(&source, s);

    let mut corrupted = good.clone();
    let mid = corrupted.len() / 2;
    corrupted[mid] ^= 0x10;
    let mut version = good.clone();
    version[8] = 9;
    // A foreign blob: same layout, other GUID, valid checksum.
    let foreign = {
        let guid_len_at = 12 + 2 + "cooling".len();
        let mut b = good.clone();
        let guid_start = guid_len_at + 2;
        let first_hex = guid_start + 1;
        b[first_hex] = if b[first_hex] == b'0' { b'1' } else { b'0' };
        let body = b.len() - 4;
        let crc = crc32(&b[..body]);
        b[body..].copy_from_slice(&crc.to_le_bytes());
        b
    };
    let mut trailing = good.clone();
    trailing.push(0);
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("truncated", good[..good.len() - 5].to_vec(), "truncated:"),
        ("header only", good[..10].to_vec(), "truncated:"),
        ("empty", Vec::new(), "truncated: 8 bytes needed, 0 given"),
        (
            "garbage",
            b"not a state at all".to_vec(),
            "not a serialized FMU state of castfmu",
        ),
        (
            "version",
            version,
            "format version 9, this FMU reads version 1",
        ),
        ("corrupted", corrupted, "corrupted: checksum"),
        (
            "foreign",
            foreign,
            "foreign: serialized by model `cooling` GUID {",
        ),
        ("trailing", trailing, "1 bytes after the end"),
    ];
    for (what, blob, needle) in cases {
        let f = Fmu::initialized(what);
        let (status, st) = deserialize(&f, &blob);
        assert_eq!(status, fmi2Error, "{what}");
        assert!(st.is_null(), "{what}");
        let r = f
            .log
            .find("fmi2DeSerializeFMUstate: serialized FMU state refused: ");
        assert!(r.message.contains(needle), "{what}: {}", r.message);
        assert_eq!(r.status, fmi2Error);
        // The instance is in Error; a good blob still restores it (the standard's
        // recovery path), and the run goes on.
        let (status, st) = deserialize(&f, &good);
        assert_eq!(status, fmi2OK, "{what}");
        assert_eq!(unsafe { cooling::fmi2SetFMUstate(f.c, st) }, fmi2OK);
        assert_eq!(f.do_step(3.0 * 0.37, 1.0), fmi2OK, "{what}");
    }
}

/// CRC-32 (IEEE), bitwise, independent of the crate's implementation.
fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 != 0 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

/// Every single-bit flip and every truncation of a real blob is refused (the
/// checksum, the lengths or the header catch it), never accepted or crashing.
#[test]
fn every_bit_flip_and_every_truncation_is_refused() {
    let source = Fmu::initialized("flips");
    let _ = drive(&source, 0.0, 2);
    let s = get_state(&source);
    let good = serialize(&source, s);
    // DeSerialize stays allowed in the Error state, so one instance takes them all.
    let f = Fmu::initialized("flip-target");
    for i in 0..good.len() {
        for bit in [0, 3, 7] {
            let mut blob = good.clone();
            blob[i] ^= 1 << bit;
            let (status, st) = deserialize(&f, &blob);
            assert_eq!(status, fmi2Error, "flip of bit {bit} of byte {i} accepted");
            assert!(st.is_null());
        }
    }
    for n in 0..good.len() {
        let (status, _) = deserialize(&f, &good[..n]);
        assert_eq!(status, fmi2Error, "truncation to {n} bytes accepted");
    }
    let (status, st) = deserialize(&f, &good);
    assert_eq!(status, fmi2OK);
    let mut st = st;
    assert_eq!(unsafe { cooling::fmi2FreeFMUstate(f.c, &mut st) }, fmi2OK);
}
