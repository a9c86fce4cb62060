//! Command-line arguments of `castfmu` (clap derive). Each subcommand's arguments turn
//! into the options struct of its module, so the modules never see clap.

use std::path::PathBuf;

use clap::{Parser, Subcommand, ValueEnum};

/// Casting-defect physics as FMI 2.0 co-simulation FMUs.
///
/// Runs scenes natively (`run`), packs the FMUs (`pack`) and measures the
/// speed/accuracy trade of the presets (`bench`).
#[derive(Debug, Parser)]
#[command(name = "castfmu", version, propagate_version = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a scene natively and write its results.
    ///
    /// Writes into the output directory: probes.csv (time series, fmpy's CSV layout),
    /// fields/*.vtu and fields/<scene>.pvd (open the .pvd in ParaView), PNG pictures of
    /// the fields and probe curves, and summary.json. Shows a progress bar when stdout
    /// is a terminal and prints a summary at the end.
    Run {
        /// Scene file (TOML), e.g. scenes/a356-plate-thermal.toml.
        #[arg(value_name = "SCENE.toml")]
        scene: PathBuf,
        /// Output directory [default: out/<scene name>].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Speed/accuracy preset; overrides the scene's. Explicit mesh and time-step
        /// keys in the scene still win.
        #[arg(long, value_enum, value_name = "PRESET")]
        preset: Option<PresetArg>,
    },
    /// Run a coupled scene: Casting.fmu and Bifilm.fmu chained through FMI.
    ///
    /// Loads the packed FMUs (target/fmu, or the paths in the scene) through their C
    /// ABI and runs the scene's time line: the casting alone with long communication
    /// steps, each bifilm immersed at its start with the casting's window over its
    /// domain sending the liquid's velocity as its far field, its run ended when the
    /// dendrites hold it or its immersion is over, its pore origins then sent back.
    /// Every state is saved before a step; a discarded step is rolled back and
    /// halved. Writes casting.csv, casting-reference.csv (the casting without the
    /// feedback), bifilm-NAME.csv and summary.json.
    Couple {
        /// Coupled scene (TOML with model = "couple"), e.g. scenes/coupled-plate-tracer.toml.
        #[arg(value_name = "SCENE.toml")]
        scene: PathBuf,
        /// Output directory [default: out/<scene name>].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Speed/accuracy preset of every model; overrides the scenes'.
        #[arg(long, value_enum, value_name = "PRESET")]
        preset: Option<PresetArg>,
        /// Directory of Casting.fmu and Bifilm.fmu [default: target/fmu].
        #[arg(long, value_name = "DIR")]
        fmu_dir: Option<PathBuf>,
        /// Run the same chain on the models linked into castfmu instead of the FMUs'
        /// C ABI (no FMU needed): the reference the FMI route is compared with.
        #[arg(long)]
        in_process: bool,
        /// Write the chain as an SSP 1.0 package (SystemStructure.ssd and the FMUs) to
        /// this file instead of running it; docs/COUPLING.md says what SSP can hold.
        #[arg(long, value_name = "FILE.ssp")]
        export_ssp: Option<PathBuf>,
    },
    /// Calibration aid for the pore model: run a porosity scene over a grid of d0, n0
    /// and alpha and tabulate the pores.
    ///
    /// Runs the full-factorial grid of the lists (a list left out keeps the scene's
    /// value), each to complete solidification, and prints a markdown table with a
    /// row per run: casting porosity f_P, max porosity, mean pore diameter, mean
    /// liquid fraction at pore origin, the slopes of porosity and pore diameter
    /// against the local cooling rate (log-log least squares), the hydrogen balance
    /// and the wall time.
    /// Writes the same table at full precision to <out>/sweep.csv.
    Sweep {
        /// Porosity scene file (TOML with physics.porosity = true).
        #[arg(value_name = "SCENE.toml")]
        scene: PathBuf,
        /// Initial pore diameters d0 in m, comma-separated, e.g. 2e-6,3e-6,5e-6.
        #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
        d0: Option<String>,
        /// Inclusion densities n0 in 1/m^3, comma-separated, e.g. 1e11,2e11,5e11.
        #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
        n0: Option<String>,
        /// Pore shape factors alpha (1 = spherical), comma-separated, e.g. 1,2,4.
        #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
        alpha: Option<String>,
        /// Speed/accuracy preset for every run; overrides the scene's.
        #[arg(long, value_enum, value_name = "PRESET")]
        preset: Option<PresetArg>,
        /// Output directory of sweep.csv [default: out/sweep-<scene name>].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Build the FMUs: target/fmu/Casting.fmu and target/fmu/Bifilm.fmu (load on Linux
    /// with glibc >= 2.28).
    ///
    /// Cross-links the model library with cargo-zigbuild for
    /// x86_64-unknown-linux-gnu.2.28 (zig from the .venv that scripts/setup.sh makes),
    /// then zips binaries/linux64/<model>.so, modelDescription.xml and
    /// documentation/index.html.
    Pack {
        /// Directory the .fmu files are written to [default: <workspace>/target/fmu].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Cargo target directory for the build [default: $CARGO_TARGET_DIR or
        /// <workspace>/target].
        #[arg(long, value_name = "DIR")]
        target_dir: Option<PathBuf>,
        /// Also write each generated modelDescription.xml to
        /// modelDescription/<model>.xml (the committed, reviewable copy).
        #[arg(long)]
        update_descriptions: bool,
        /// Do not build: zip the shared libraries already in the target directory.
        #[arg(long)]
        no_build: bool,
    },
    /// Measure error against the analytic answer and wall time for every preset.
    ///
    /// Prints a table: preset, mesh, time step, error, wall time. `porosity`: the
    /// cost of the pores on the balanced plate (off vs on, medians of 3), the
    /// three castings' pores against the cooling rate, and their trend at the fast
    /// and balanced presets.
    Bench {
        /// Benchmark name, e.g. `stefan`.
        #[arg(value_name = "NAME")]
        name: String,
        /// plate-flow: also run the accurate preset (26 × 300 cells, Δt 0.15 s; tens
        /// of minutes) and compare the fast and balanced runs with it. porosity: also
        /// run the three castings at the accurate preset (~15 min each) for the
        /// trend-against-resolution table. shedding: also d/16 at T/65 with BDF2 and
        /// backward Euler's rows (about 1.5 h).
        #[arg(long)]
        accurate: bool,
    },
}

/// The speed/accuracy presets (`fast`, `balanced`, `accurate`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PresetArg {
    /// Coarse mesh, large steps: seconds.
    Fast,
    /// The default trade.
    Balanced,
    /// Fine mesh, small steps: the reference answer.
    Accurate,
}

impl PresetArg {
    pub fn name(self) -> &'static str {
        match self {
            PresetArg::Fast => "fast",
            PresetArg::Balanced => "balanced",
            PresetArg::Accurate => "accurate",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn arguments_are_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn run_parses() {
        let cli = Cli::try_parse_from(["castfmu", "run", "s.toml", "--preset", "fast"]).unwrap();
        match cli.command {
            Command::Run { scene, out, preset } => {
                assert_eq!(scene, PathBuf::from("s.toml"));
                assert_eq!(out, None);
                assert_eq!(preset, Some(PresetArg::Fast));
            }
            other => panic!("parsed as {other:?}"),
        }
    }

    #[test]
    fn sweep_parses_lists_as_text() {
        let cli = Cli::try_parse_from([
            "castfmu",
            "sweep",
            "p.toml",
            "--d0",
            "2e-6,3e-6",
            "--alpha",
            "-1",
            "--preset",
            "fast",
        ])
        .unwrap();
        match cli.command {
            Command::Sweep {
                d0,
                n0,
                alpha,
                preset,
                ..
            } => {
                assert_eq!(d0.as_deref(), Some("2e-6,3e-6"));
                assert_eq!(n0, None);
                // A negative value reaches the list parser, which names the flag.
                assert_eq!(alpha.as_deref(), Some("-1"));
                assert_eq!(preset, Some(PresetArg::Fast));
            }
            other => panic!("parsed as {other:?}"),
        }
    }

    #[test]
    fn unknown_preset_lists_the_allowed_ones() {
        let err =
            Cli::try_parse_from(["castfmu", "run", "s.toml", "--preset", "quick"]).unwrap_err();
        let text = err.to_string();
        assert!(text.contains("fast") && text.contains("accurate"), "{text}");
    }
}
