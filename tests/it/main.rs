//! The integration tests, one binary with a module per area (the layout
//! ripgrep and parry use): one link instead of one per file. Shared
//! helpers are the `*_support`, `common` and `ground_truth` modules.

mod common;
mod ground_truth;
mod mesh_support;
mod surface_support;
mod topology_support;

mod canon_diff;
mod fault_cli;
mod fixture_snapshots;
mod io_cli;
mod io_obj;
mod io_off;
mod io_ply;
mod io_props;
mod io_stl;
mod io_stl_cli;
mod library_api;
mod mesh_builtin;
mod mesh_cli;
mod mesh_poly;
mod mesh_pslg;
mod mesh_pslg_cli;
mod mesh_pslg_random;
mod mesh_quality;
mod mesh_random;
mod mesh_sizing;
mod mesh_threads;
mod render_cli;
mod render_cycles;
mod render_frames;
mod render_polygon;
mod render_svg;
mod surface_build;
mod surface_cli;
mod surface_props;
mod surface_snapshots;
mod surface_topology;
mod surface_words;
mod topology_fast;
mod topology_fixtures;
mod topology_props;
mod topology_shortest;
mod topology_surfaces;
