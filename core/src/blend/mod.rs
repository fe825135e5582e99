//! Advanced raster graphics (SYLLABUS 9): the blend equation with the OpenGL factors, stepped
//! per channel, and the vertices a triangle list, strip, fan or indexed buffer sends.

pub mod equation;
pub mod passes;
pub mod primitives;

pub use equation::{BlendError, BlendInput, Blended, Factor, blend};
pub use passes::{PassScene, Passes, PassesError, PassesInput, passes};
pub use primitives::{PrimitiveKind, Primitives, PrimitivesError, PrimitivesInput, primitives};
