//! `castfmu`: parse the command line, run the command, print errors as messages.
//!
//! Exit status: 0 on success, 1 on any error (bad arguments included), with the error
//! and its causes on stderr — never a panic backtrace.

use std::process::ExitCode;

use clap::Parser;

use castfmu::cli::{Cli, Command};
use castfmu::{bench, couple, pack, run, sweep};

fn main() -> ExitCode {
    // A panic is a bug; say so in one line instead of the default panic report.
    std::panic::set_hook(Box::new(|info| {
        eprintln!("castfmu: internal error (please report it): {info}");
    }));
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            // --help and --version print to stdout and succeed; usage errors fail.
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::FAILURE
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    match std::panic::catch_unwind(|| execute(cli)) {
        Ok(Ok(())) => ExitCode::SUCCESS,
        Ok(Err(e)) => {
            eprintln!("error: {e}");
            for cause in e.chain().skip(1) {
                eprintln!("  caused by: {cause}");
            }
            ExitCode::FAILURE
        }
        // The hook has printed the message.
        Err(_) => ExitCode::FAILURE,
    }
}

fn execute(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Run { scene, out, preset } => {
            let summary = run::run(&run::RunOptions {
                scene,
                out,
                preset: preset.map(|p| p.name().to_string()),
            })?;
            println!("{summary}");
        }
        Command::Couple {
            scene,
            preset,
            fmu_dir,
            export_ssp: Some(ssp),
            ..
        } => {
            let dir = match fmu_dir {
                Some(d) => d,
                None => couple::default_fmu_dir()?,
            };
            let preset = preset.map(|p| p.name());
            let scene = couple::CoupleScene::load(&scene, preset, &dir)?;
            couple::ssp::export(&scene, &ssp)?;
            println!("wrote {}", ssp.display());
        }
        Command::Couple {
            scene,
            out,
            preset,
            fmu_dir,
            in_process,
            export_ssp: None,
        } => {
            let report = couple::couple(&couple::CoupleOptions {
                scene,
                out,
                preset: preset.map(|p| p.name().to_string()),
                fmu_dir,
                in_process,
            })?;
            print!("{report}");
        }
        Command::Sweep {
            scene,
            d0,
            n0,
            alpha,
            preset,
            out,
        } => {
            let opts = sweep::SweepOptions {
                scene,
                d0,
                n0,
                alpha,
                preset: preset.map(|p| p.name().to_string()),
                out,
            };
            let report = sweep::sweep(&opts, |k, n, row| {
                let status = match &row.outcome {
                    Ok(r) => format!("done in {:.1} s", r.wall_time),
                    Err(e) => format!("failed: {e}"),
                };
                let p = row.point;
                eprintln!(
                    "sweep {k}/{n}: d0 {:e} m, n0 {:e} 1/m^3, alpha {}: {status}",
                    p.d0, p.n0, p.alpha
                );
            })?;
            print!("{}", report.markdown());
            println!("wrote {}", report.csv.display());
        }
        Command::Pack {
            out,
            target_dir,
            update_descriptions,
            no_build,
        } => {
            let packed = pack::pack(&pack::PackOptions {
                out_dir: out,
                target_dir,
                update_descriptions,
                build: !no_build,
            })?;
            for fmu in packed {
                println!("wrote {}", fmu.path.display());
                if let Some(d) = fmu.description_written {
                    println!("wrote {}", d.display());
                }
            }
        }
        Command::Bench { name, accurate } => {
            let table = bench::bench_with(&name, bench::BenchOptions { accurate })?;
            println!("{table}");
        }
    }
    Ok(())
}
