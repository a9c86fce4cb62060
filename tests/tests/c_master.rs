//! The FMUs in a C master (tests/c/master.c, built here with the system C compiler):
//! dlopen, instantiate, a parameter, 10 steps, outputs, FMU state saved, restored and
//! deserialized, freed. Its outputs equal fmpy's run of the same calls
//! (tests/c/fmpy_master.py) bit for bit, and it runs under valgrind with no error and
//! no leak.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Command;

use castfmu_tests::c::{build_master, run};
use castfmu_tests::{ensure_fmu, workspace_root};

/// One FMU's run: the step size and the parameters set (small meshes: valgrind runs
/// the same calls some 50 times slower).
struct Case {
    id: &'static str,
    step: &'static str,
    parameters: &'static [&'static str],
}

const CASES: [Case; 2] = [
    Case {
        id: "Casting",
        step: "1.0",
        parameters: &["mesh.nx=4", "mesh.ny=40", "boundary.bottom.htc=1500"],
    },
    Case {
        id: "Bifilm",
        step: "0.001",
        parameters: &[
            "numerics.preset=0",
            "mesh.nx=11",
            "mesh.ny=21",
            "solid.rings=3",
        ],
    },
];

/// The packed FMU `id` unzipped into `dir` (what both masters load).
fn unzip(id: &str, dir: &Path) -> PathBuf {
    let file = std::fs::File::open(ensure_fmu(id)).expect("FMU opens");
    let mut archive = zip::ZipArchive::new(file).expect("the FMU is a zip");
    let out = dir.join(id);
    for k in 0..archive.len() {
        let mut entry = archive.by_index(k).expect("zip entry");
        let Some(name) = entry.enclosed_name() else {
            panic!("{id}.fmu: an entry leaves the directory");
        };
        let path = out.join(name);
        if entry.is_dir() {
            std::fs::create_dir_all(&path).expect("create directory");
            continue;
        }
        std::fs::create_dir_all(path.parent().expect("an entry has a directory"))
            .expect("create directory");
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).expect("readable zip entry");
        std::fs::write(&path, bytes).expect("write entry");
    }
    out
}

/// Runs `cmd` to success and returns its stdout; panics with its stderr otherwise.
fn stdout_of(cmd: Command, what: &str) -> String {
    let out = run(cmd, what);
    assert!(
        out.status.success(),
        "{what} failed ({}):\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8 output")
}

fn c_master(exe: &Path, fmu_dir: &Path, case: &Case) -> Command {
    let mut cmd = Command::new(exe);
    cmd.arg(fmu_dir).arg(case.step).args(case.parameters);
    cmd
}

fn fmpy_master(fmu_dir: &Path, case: &Case) -> Command {
    let root = workspace_root();
    let python = root.join(".venv").join("bin").join("python");
    assert!(
        python.is_file(),
        "{} is missing: scripts/setup.sh creates the venv with fmpy",
        python.display()
    );
    let mut cmd = Command::new(python);
    cmd.arg(root.join("tests").join("c").join("fmpy_master.py"))
        .arg(fmu_dir)
        .arg(case.step)
        .args(case.parameters);
    cmd
}

/// `PHASE STEP NAME VALUE` lines of one phase, keyed by (step, name).
fn phase<'a>(text: &'a str, name: &str) -> Vec<(&'a str, &'a str, &'a str)> {
    text.lines()
        .filter_map(|l| {
            let mut f = l.split(' ');
            let (p, step, var, value) = (f.next()?, f.next()?, f.next()?, f.next()?);
            (p == name).then_some((step, var, value))
        })
        .collect()
}

/// The first line where `a` and `b` differ, with a Real's two values decoded.
fn first_difference(a: &str, b: &str) -> Option<String> {
    let decode = |l: &str| {
        let bits = l.rsplit(' ').next().unwrap_or("");
        match u64::from_str_radix(bits, 16) {
            Ok(b) if bits.len() == 16 => format!("{l}  (= {:e})", f64::from_bits(b)),
            _ => l.to_string(),
        }
    };
    let (la, lb): (Vec<_>, Vec<_>) = (a.lines().collect(), b.lines().collect());
    if let Some(k) = la.iter().zip(&lb).position(|(x, y)| x != y) {
        return Some(format!(
            "line {}:\n  C:    {}\n  fmpy: {}",
            k + 1,
            decode(la[k]),
            decode(lb[k])
        ));
    }
    (la.len() != lb.len()).then(|| format!("C printed {} lines, fmpy {}", la.len(), lb.len()))
}

#[test]
fn c_master_equals_fmpy_bit_for_bit() {
    let root = workspace_root();
    let dir = tempfile::tempdir().expect("temporary directory");
    let exe = build_master(&root, dir.path());
    for case in &CASES {
        let fmu_dir = unzip(case.id, dir.path());
        let c = stdout_of(
            c_master(&exe, &fmu_dir, case),
            &format!("the C master on {}", case.id),
        );
        let py = stdout_of(
            fmpy_master(&fmu_dir, case),
            &format!("fmpy_master.py on {}", case.id),
        );

        let init = phase(&c, "init");
        assert!(
            !init.is_empty(),
            "{}: the C master printed no output",
            case.id
        );
        let run = phase(&c, "run");
        assert_eq!(
            run.len(),
            10 * init.len(),
            "{}: 10 steps of every output",
            case.id
        );
        // fmi2SetFMUstate to the state after step 5 continues bit for bit.
        let after_save: Vec<_> = run
            .iter()
            .filter(|(s, _, _)| s.parse::<u32>().unwrap_or(0) > 5)
            .collect();
        let replay = phase(&c, "replay");
        assert!(
            replay.iter().eq(after_save.iter().copied()),
            "{}: steps 6-10 after fmi2SetFMUstate differ from the first run",
            case.id
        );
        // So does the deserialized state of both FMUs (docs/FMI.md "Bifilm.fmu": its
        // step depends on the state alone).
        let deserialized = phase(&c, "deserialized");
        assert_eq!(
            deserialized.len(),
            after_save.len(),
            "{}: deserialized steps",
            case.id
        );
        assert!(
            deserialized.iter().eq(after_save.iter().copied()),
            "{}: steps 6-10 after fmi2DeSerializeFMUstate differ from the first run",
            case.id
        );

        if let Some(d) = first_difference(&c, &py) {
            panic!("{}: the C master and fmpy differ at {d}", case.id);
        }
        eprintln!(
            "{}: C master = fmpy on {} lines ({} outputs x 21 points), bit for bit",
            case.id,
            c.lines().count(),
            init.len()
        );
    }
}

#[test]
fn c_master_runs_under_valgrind_without_error_or_leak() {
    let root = workspace_root();
    let dir = tempfile::tempdir().expect("temporary directory");
    let exe = build_master(&root, dir.path());
    let found = Command::new("valgrind").arg("--version").output();
    assert!(
        found.is_ok_and(|o| o.status.success()),
        "valgrind is missing: scripts/setup.sh installs it"
    );
    for case in &CASES {
        let fmu_dir = unzip(case.id, dir.path());
        let plain = stdout_of(
            c_master(&exe, &fmu_dir, case),
            &format!("the C master on {}", case.id),
        );
        let mut cmd = Command::new("valgrind");
        // Errors and definite or possible leaks (valgrind's default leak kinds) fail the
        // run; nothing is suppressed. Still-reachable blocks are not leaks: the variable
        // tables in the library's `OnceLock`s, which stay mapped after dlclose because
        // the libraries are linked NODELETE (fmus/casting/build.rs).
        cmd.args([
            "--error-exitcode=1",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,possible",
        ]);
        cmd.arg(&exe)
            .arg(&fmu_dir)
            .arg(case.step)
            .args(case.parameters);
        let out = run(cmd, "valgrind");
        let log = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.success(),
            "{}: valgrind found errors:\n{log}",
            case.id
        );
        assert!(
            log.contains("ERROR SUMMARY: 0 errors from 0 contexts"),
            "{}:\n{log}",
            case.id
        );
        assert!(
            log.contains("definitely lost: 0 bytes") || log.contains("All heap blocks were freed"),
            "{}:\n{log}",
            case.id
        );
        assert!(
            String::from_utf8_lossy(&out.stdout) == plain,
            "{}: the outputs under valgrind differ from the plain run",
            case.id
        );
        let summary: Vec<_> = log
            .lines()
            .filter(|l| {
                [
                    "in use at exit",
                    "definitely lost",
                    "indirectly lost",
                    "possibly lost",
                    "still reachable",
                    "ERROR SUMMARY",
                ]
                .iter()
                .any(|k| l.contains(k))
            })
            .collect();
        eprintln!("{} under valgrind:\n{}", case.id, summary.join("\n"));
    }
}
