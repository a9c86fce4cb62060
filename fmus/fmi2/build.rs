//! Compiles the variadic capturing logger of the tests (tests/support/logger.c) and
//! links it into test targets only: variadic functions cannot be defined in stable
//! Rust, and a master's logger is such a C function.
//!
//! The object is never part of the library itself. A failing C compiler (say, in an
//! unusual cross build of an FMU) is a warning, not an error: only the tests need it.

fn main() {
    println!("cargo:rerun-if-changed=tests/support/logger.c");
    // `castfmu pack` cross-links the FMU with zig (cargo-zigbuild sets CC to its zig
    // wrapper); that build never links tests, so the logger is not needed there.
    let zig_build = std::env::vars().any(|(k, v)| k.starts_with("CC") && v.contains("zig"));
    if zig_build {
        return;
    }
    let built = cc::Build::new()
        .file("tests/support/logger.c")
        .warnings(true)
        .cargo_metadata(false)
        .try_compile_intermediates();
    match built {
        Ok(objects) => {
            for object in objects {
                println!("cargo:rustc-link-arg-tests={}", object.display());
            }
        }
        Err(e) => println!(
            "cargo:warning=tests/support/logger.c not compiled ({e}); the tests will not link"
        ),
    }
}
