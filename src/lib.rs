//! cg-workbench: the app package. The window (egui/eframe), the tiny-skia canvases and the
//! command line, all showing traces computed by `cg-core`.

pub mod app;
pub mod canvas;
pub mod cli;
pub mod commands;
pub mod fonts;
pub mod lessons;
pub mod notation;
pub mod panels;
pub mod platform;
#[cfg(target_arch = "wasm32")]
pub mod web;
pub mod widgets;

pub use app::WorkbenchApp;

/// The window's painter: what `app::run` is given (the command line's `--painter` maps to it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Painter {
    /// OpenGL through glow.
    Glow,
    /// wgpu.
    Wgpu,
}
