//! Developer check: Stefan at the presets and the plate at a preset.
//! `cargo run --release -p castfmu-core --example quick -- [stefan|plate] [preset]`
use castfmu_core::config::Preset;
use castfmu_core::verification::*;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let what = args.get(1).map(String::as_str).unwrap_or("stefan");
    let preset = match args.get(2).map(String::as_str) {
        Some("fast") => Preset::Fast,
        Some("accurate") => Preset::Accurate,
        _ => Preset::Balanced,
    };
    match what {
        "stefan" => {
            for p in Preset::ALL {
                let r = run_stefan_preset(p).expect("stefan");
                println!("{:9} nx={:4} dt={:.4} front={:.5} exact={:.5} err={:.3e} wall={:.3}s energy={:.1e}",
                    p.name(), r.nx, r.dt, r.front, r.exact, r.error, r.wall_time, r.energy_balance_error);
            }
        }
        "space" => {
            for nx in [50, 100, 200, 400, 800] {
                let r = run_stefan(Some(nx), Some(0.002)).expect("stefan");
                println!("nx={nx} err={:.4e} wall={:.2}", r.error, r.wall_time);
            }
        }
        "time" => {
            for dt in [2.0, 1.0, 0.5, 0.25, 0.125] {
                let r = run_stefan(Some(2000), Some(dt)).expect("stefan");
                println!(
                    "dt={dt} err={:.4e} signed={:.4e} wall={:.2}",
                    r.error,
                    (r.front - r.exact) / r.exact,
                    r.wall_time
                );
            }
        }
        "orders" => {
            let mut prev: Option<(f64, f64)> = None;
            for nx in [25, 50, 100, 200, 400] {
                let r = run_stefan(Some(nx), Some(0.01)).expect("stefan");
                let h = 0.25 / nx as f64;
                let o = prev.map(|(e, hp)| observed_order(e, r.error, hp, h));
                println!(
                    "space nx={nx} dt=0.01 err={:.4e} wall={:.2}s order={:?}",
                    r.error, r.wall_time, o
                );
                prev = Some((r.error, h));
            }
            let reference = run_stefan(Some(400), Some(0.025)).expect("ref").front;
            let mut prev: Option<(f64, f64)> = None;
            for dt in [4.0, 2.0, 1.0, 0.5, 0.25] {
                let r = run_stefan(Some(400), Some(dt)).expect("stefan");
                let e = (r.front - reference).abs() / reference;
                let o = prev.map(|(ep, dp)| observed_order(ep, e, dp, dt));
                println!("time nx=400 dt={dt} self-err={:.4e} analytic-err={:.4e} wall={:.2}s order={:?}", e, r.error, r.wall_time, o);
                prev = Some((e, dt));
            }
        }
        "column" => {
            let mut cfg = plate_config().expect("cfg");
            cfg.preset = preset;
            let mut sim = castfmu_core::casting::CastingSimulation::new(&cfg).expect("sim");
            sim.run_to_end(2.0, |_| {}).expect("run");
            let m = sim.mesh();
            let f = sim.fields();
            let tab = sim.enthalpy_table();
            for j in (0..m.ny).step_by(m.ny / 15) {
                let c = m.index(m.nx / 2, j);
                println!(
                    "y={:.4} t_f={:.1}s mean rate={:.3}K/s Ny={:.1} SI = {:.3} (C s)^0.5/mm",
                    m.yc[j],
                    f.solidification_time[c],
                    (tab.liquidus() - tab.solidus()) / f.solidification_time[c],
                    f.niyama[c],
                    f.niyama[c] / 1000.0
                );
            }
        }
        "lambda" => {
            let cfg = stefan_config().expect("cfg");
            let p = NeumannProblem::from_config(&cfg);
            println!(
                "lambda {:.6} s(end) {:.6} m",
                neumann_lambda(&p).expect("l"),
                stefan_front(&p, cfg.time.end).expect("s")
            );
        }
        "big" => {
            let mut cfg = plate_config().expect("cfg");
            cfg.mesh.nx = Some(args[2].parse().expect("nx"));
            cfg.mesh.ny = Some(args[3].parse().expect("ny"));
            cfg.time.dt = Some(args[4].parse().expect("dt"));
            let t = std::time::Instant::now();
            let mut sim = castfmu_core::casting::CastingSimulation::new(&cfg).expect("new");
            println!("setup {:.2}s", t.elapsed().as_secs_f64());
            for _ in 0..3 {
                let r = sim.advance(cfg.time.dt.unwrap_or(1.0));
                println!(
                    "{:?} {:.2}s {:?}",
                    r,
                    t.elapsed().as_secs_f64(),
                    sim.totals().energy_balance_error
                );
            }
        }
        "htc" => {
            let chill: f64 = args[3].parse().expect("chill");
            let side: f64 = args[4].parse().expect("side");
            let mut cfg = plate_config().expect("cfg");
            cfg.preset = preset;
            cfg.boundary.bottom.htc = chill;
            cfg.boundary.left.htc = side;
            cfg.boundary.right.htc = side;
            let r = run_plate_config(&cfg, 1.0).expect("plate");
            println!(
                "chill {chill} side {side}: rates {:?} t_solid {:.1} wall {:.2} it {}",
                r.cooling_rate_range,
                r.totals.solidification_end_time,
                r.wall_time,
                r.newton_iterations
            );
        }
        _ => {
            let r = run_plate(preset, 1.0).expect("plate");
            println!("{:?}", r);
        }
    }
}
