//! The C side of the tests: the system C compiler, the FMI 2.0 standard headers
//! vendored in `tests/c/fmi2/` (the 2.0.4 headers fmi-sys's bindgen reads), the
//! generated header's directory, and the C master `tests/c/master.c`.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The standard headers, relative to the workspace root.
pub const STANDARD_HEADERS: &str = "tests/c/fmi2";
/// The directory of the generated `castfmu_fmi2.h`, relative to the workspace root.
pub const GENERATED_HEADERS: &str = "fmus/fmi2/include";
/// The C master, relative to the workspace root.
pub const MASTER: &str = "tests/c/master.c";
/// The warnings the C code is compiled with: every warning an error, so a signature
/// that differs between the standard's and the generated header fails the build.
pub const WARNINGS: [&str; 3] = ["-Wall", "-Wextra", "-Werror"];

/// `$CC`, else `cc`, with the warnings and `includes` on the include path, in order.
pub fn compiler(includes: &[&Path]) -> Command {
    let cc = std::env::var_os("CC").unwrap_or_else(|| "cc".into());
    let mut cmd = Command::new(cc);
    cmd.args(WARNINGS);
    for dir in includes {
        cmd.arg("-I").arg(dir);
    }
    cmd
}

/// Runs `cmd`; panics naming `what` when it cannot start.
pub fn run(mut cmd: Command, what: &str) -> Output {
    cmd.output()
        .unwrap_or_else(|e| panic!("{what}: cannot run {cmd:?}: {e}"))
}

/// Compiles the C master of `root` into `dir/c_master` (C11, optimised, with debug
/// information for valgrind's reports) and returns its path; panics with the
/// compiler's messages when it does not compile.
pub fn build_master(root: &Path, dir: &Path) -> PathBuf {
    let exe = dir.join("c_master");
    let mut cmd = compiler(&[&root.join(STANDARD_HEADERS), &root.join(GENERATED_HEADERS)]);
    cmd.args(["-std=c11", "-O2", "-g"])
        .arg(root.join(MASTER))
        .arg("-o")
        .arg(&exe)
        .arg("-ldl");
    let out = run(cmd, "the C master");
    assert!(
        out.status.success(),
        "{MASTER} does not compile:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    exe
}
