//! cg-workbench: the app package. The window (egui/eframe), the tiny-skia canvases and the
//! command line, all showing traces computed by `cg-core`.

pub mod app;
pub mod canvas;
pub mod cli;
pub mod cli_input;
pub mod cli_render;
pub mod commands;
pub mod fonts;
pub mod lessons;
pub mod panels;
pub mod widgets;

pub use app::WorkbenchApp;
