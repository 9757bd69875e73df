//! Benchmark of one global assembly of the full lumbar model (four discs, 12 288 hexahedra):
//! median wall time of a residual-only assembly and of a residual + tangent assembly, on one
//! thread, at a deformed state (the coupled component after `POINTS` points of the trunk
//! flexion of `tests/lumbar_coupled.rs`, to 20°, so that fibres are stretched and the bodies
//! have moved). The pattern and scatter table are built by a first tangent assembly outside
//! the timing, as in the solver.
//!
//! `cargo run --release -p spine-tissue --example assembly_bench [-- REPEATS [coarse|full] [POINTS]]`
//! (default 20 repeats of each, full mesh, 3 points). Prints the medians in ms of the wall time
//! and of the thread's CPU time (which leaves out the waits for a core on a shared machine),
//! and a checksum of the residual and of the matrix values (so that two builds can be
//! compared).

use spine_tissue::assembly::{Assembler, Request};
use spine_tissue::benchmark::{median, trunk_flexion_inputs};
use spine_tissue::lumbar::component::{CoupledLumbar, CoupledSettings};
use spine_tissue::lumbar::MeshResolution;
use spine_tissue::model::DofMap;
use spine_tissue::solver::NewtonSettings;
use std::time::Instant;

/// CPU time (s) the calling thread has run (`CLOCK_THREAD_CPUTIME_ID`; `None` off 64-bit
/// Linux). Unlike the wall time it leaves out the time the thread waits for a core, which
/// on a shared machine is most of the noise.
#[cfg(all(target_os = "linux", target_pointer_width = "64"))]
fn thread_cpu_time() -> Option<f64> {
    #[repr(C)]
    struct Timespec {
        sec: i64,
        nsec: i64,
    }
    unsafe extern "C" {
        fn clock_gettime(clock: i32, tp: *mut Timespec) -> i32;
    }
    const CLOCK_THREAD_CPUTIME_ID: i32 = 3;
    let mut t = Timespec { sec: 0, nsec: 0 };
    // SAFETY: clock_gettime (libc, linked by std) writes one timespec into `t`.
    let rc = unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut t) };
    (rc == 0).then_some(t.sec as f64 + 1e-9 * t.nsec as f64)
}

#[cfg(not(all(target_os = "linux", target_pointer_width = "64")))]
fn thread_cpu_time() -> Option<f64> {
    None
}

/// Wall and thread CPU time (s) of `f`.
fn timed<T>(f: impl FnOnce() -> T) -> (T, f64, Option<f64>) {
    let cpu = thread_cpu_time();
    let start = Instant::now();
    let out = f();
    let wall = start.elapsed().as_secs_f64();
    let cpu = cpu.zip(thread_cpu_time()).map(|(a, b)| b - a);
    (out, wall, cpu)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let repeats: usize = args.first().map_or(Ok(20), |s| s.parse())?;
    let mesh = match args.get(1).map(String::as_str) {
        Some("coarse") => MeshResolution::COARSE,
        _ => MeshResolution::FULL,
    };
    let points: usize = args.get(2).map_or(Ok(3), |s| s.parse())?;
    let mut fe = CoupledLumbar::new(&CoupledSettings {
        mesh,
        newton: NewtonSettings {
            threads: 1,
            ..CoupledSettings::default().newton
        },
        ..Default::default()
    })?;
    for k in 1..=points {
        let theta = 20f64.to_radians() * k as f64 / points as f64;
        fe.solve_point(k as f64, &trunk_flexion_inputs(theta))?;
    }
    let model = &fe.lumbar.model;
    let state = &fe.state;
    let dofs = DofMap::new(model)?;
    let mut assembler = Assembler::with_threads(1);
    let tangent = Request {
        tangent: true,
        shifts: None,
    };
    let residual = Request {
        tangent: false,
        shifts: None,
    };
    let (first, _) = assembler.assemble(model, &dofs, state, tangent)?;
    assembler.recycle(first);
    // Wall and CPU times of the residual-only and of the tangent assemblies.
    let mut times: [(Vec<f64>, Vec<f64>); 2] = Default::default();
    let (mut check_r, mut check_k) = (0.0, 0.0);
    for _ in 0..repeats {
        let (a, wall, cpu) = timed(|| assembler.assemble(model, &dofs, state, residual));
        let (a, _) = a?;
        times[0].0.push(wall);
        times[0].1.extend(cpu);
        check_r = a.residual.iter().map(|v| v.abs()).sum::<f64>();
        let (a, wall, cpu) = timed(|| assembler.assemble(model, &dofs, state, tangent));
        let (a, _) = a?;
        times[1].0.push(wall);
        times[1].1.extend(cpu);
        check_k = a.values.iter().map(|v| v.abs()).sum::<f64>();
        assembler.recycle(a);
    }
    let [(mut res_wall, mut res_cpu), (mut tan_wall, mut tan_cpu)] = times;
    let cpu = |v: &mut Vec<f64>| {
        if v.is_empty() {
            "n/a".to_string()
        } else {
            format!("{:.2}", 1e3 * median(v))
        }
    };
    println!(
        "{} hexahedra, {} equations, {repeats} repeats (medians, one thread, ms wall / thread CPU): residual {:.2} / {}, residual + tangent {:.2} / {}; checksums |r|_1 = {check_r:.15e}, |K|_1 = {check_k:.15e}",
        model.elements.len(),
        dofs.n_equations(),
        1e3 * median(&mut res_wall),
        cpu(&mut res_cpu),
        1e3 * median(&mut tan_wall),
        cpu(&mut tan_cpu),
    );
    Ok(())
}
