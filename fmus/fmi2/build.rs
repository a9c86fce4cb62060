//! Compiles the variadic capturing logger of the tests (tests/support/logger.c) and
//! links it into test targets only: variadic functions cannot be defined in stable
//! Rust, and a master's logger is such a C function.

fn main() {
    println!("cargo:rerun-if-changed=tests/support/logger.c");
    let objects = cc::Build::new()
        .file("tests/support/logger.c")
        .warnings(true)
        .cargo_metadata(false)
        .compile_intermediates();
    for object in objects {
        println!("cargo:rustc-link-arg-tests={}", object.display());
    }
}
