//! Benchmark of one global assembly of the full lumbar model (four discs, 12 288 hexahedra):
//! median wall time of a residual-only assembly and of a residual + tangent assembly, on one
//! thread, at a deformed state (the coupled component after `POINTS` points of the trunk
//! flexion of `tests/lumbar_coupled.rs`, to 20°, so that fibres are stretched and the bodies
//! have moved). The pattern and scatter table are built by a first tangent assembly outside
//! the timing, as in the solver.
//!
//! `cargo run --release -p spine-tissue --example assembly_bench [-- REPEATS [coarse|full] [POINTS]]`
//! (default 20 repeats of each, full mesh, 3 points). Prints the medians in ms and a checksum
//! of the residual and of the matrix values (so that two builds can be compared).

use spine_tissue::assembly::{Assembler, Request};
use spine_tissue::benchmark::trunk_flexion_inputs;
use spine_tissue::lumbar::component::{CoupledLumbar, CoupledSettings};
use spine_tissue::lumbar::MeshResolution;
use spine_tissue::model::DofMap;
use spine_tissue::solver::NewtonSettings;
use std::time::Instant;

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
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
    let (mut t_res, mut t_tan) = (Vec::new(), Vec::new());
    let (mut check_r, mut check_k) = (0.0, 0.0);
    for _ in 0..repeats {
        let start = Instant::now();
        let (a, _) = assembler.assemble(model, &dofs, state, residual)?;
        t_res.push(start.elapsed().as_secs_f64());
        check_r = a.residual.iter().map(|v| v.abs()).sum::<f64>();
        let start = Instant::now();
        let (a, _) = assembler.assemble(model, &dofs, state, tangent)?;
        t_tan.push(start.elapsed().as_secs_f64());
        check_k = a.values.iter().map(|v| v.abs()).sum::<f64>();
        assembler.recycle(a);
    }
    println!(
        "{} hexahedra, {} equations, {repeats} repeats: residual {:.2} ms, residual + tangent {:.2} ms (medians, one thread); checksums |r|_1 = {check_r:.15e}, |K|_1 = {check_k:.15e}",
        model.elements.len(),
        dofs.n_equations(),
        1e3 * median(&mut t_res),
        1e3 * median(&mut t_tan),
    );
    Ok(())
}
