//! cg-core: the computation core of cg-workbench.
//!
//! Every algorithm of the course runs here and returns a [`trace::Trace`]: its input, every step
//! a student writes down, and the result. The app and the command line only show and export
//! traces; nothing here knows about a GUI.

pub mod approx;
pub mod blend;
pub mod bresenham;
pub mod clip;
pub mod colour;
pub mod export;
pub mod foundations;
pub mod i18n;
pub mod phong;
pub mod rational;
pub mod raytrace;
pub mod render;
pub mod scanline;
pub mod storage;
pub mod texture;
pub mod trace;
pub mod trainer;
pub mod value;
pub mod wtv;

pub use export::Format;
pub use i18n::{Explain, Lang, Message};
/// The Phong panel's sphere scene, under its old path.
pub use phong::scene as phong_scene;
pub use rational::Rational;
pub use trace::{Step, Table, Trace, Value};

/// Every message catalogue of the crate, one per module, registered once here.
/// [`i18n`] indexes them on the first lookup and names no module itself.
pub(crate) const CATALOGUES: &[&[i18n::Entry]] = &[
    trace::MESSAGES,
    bresenham::MESSAGES,
    wtv::MESSAGES,
    scanline::MESSAGES,
    clip::MESSAGES,
    colour::MESSAGES,
    phong::MESSAGES,
    render::MESSAGES,
    trainer::MESSAGES,
    trainer::FOUNDATIONS_MESSAGES,
    trainer::RAYTRACE_MESSAGES,
    trainer::TEXTURE_MESSAGES,
    trainer::STORAGE_MESSAGES,
    foundations::MESSAGES,
    foundations::vector::MESSAGES,
    foundations::plane::MESSAGES,
    foundations::basis::MESSAGES,
    foundations::optics::MESSAGES,
    foundations::transform::MESSAGES,
    foundations::scene_graph::MESSAGES,
    raytrace::MESSAGES,
    raytrace::polygon::MESSAGES,
    raytrace::slab::MESSAGES,
    raytrace::intersect::MESSAGES,
    raytrace::raysum::MESSAGES,
    raytrace::octree::MESSAGES,
    raytrace::tracer::MESSAGES,
    texture::MESSAGES,
    texture::traces::MESSAGES,
    storage::MESSAGES,
    storage::rle::MESSAGES,
    storage::huffman::MESSAGES,
    storage::diff::MESSAGES,
    storage::quantize::MESSAGES,
    storage::dct::MESSAGES,
    blend::equation::MESSAGES,
    blend::primitives::MESSAGES,
    blend::passes::MESSAGES,
];
