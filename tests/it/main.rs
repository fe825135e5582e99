//! The app's integration tests in one binary (each test file used to link eframe and wgpu on
//! its own): command-line contracts (`cli*`), UI tests with snapshots (`ui*`), and what they
//! share (`common`: the UI harness; `samples`: one trace command per algorithm), and the files a
//! desktop install ships (`desktop`).

mod canvas_golden;
mod cli;
mod cli_clip;
mod cli_colour;
mod cli_export;
mod cli_foundations;
mod cli_install;
mod cli_lang;
mod cli_phong;
mod cli_props;
mod cli_raytrace;
mod cli_render;
mod cli_robust;
mod cli_scanline;
mod cli_storage;
mod cli_texture;
mod common;
mod desktop;
mod lessons;
mod samples;
mod trainer;
mod ui;
mod ui_clip;
mod ui_clippoly;
mod ui_colour;
mod ui_foundations;
mod ui_monkey;
mod ui_phong;
mod ui_pipeline;
mod ui_practice;
mod ui_raytrace;
mod ui_scanline;
mod ui_small;
mod ui_storage;
mod ui_textures;
