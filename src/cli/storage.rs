//! The `trace` commands of image storage and advanced raster graphics: `rle`, `huffman`,
//! `diff-coding`, `quantize`, `dct`, `blend` and `primitives`.

use super::Failure;
use super::numbers::{NumberError, int_list, integer, parse_numbers};
use cg_core::Trace;
use cg_core::blend::{self, Factor, PrimitiveKind};
use cg_core::storage::{dct, diff, huffman, quantize, rle};
use clap::{Args, ValueEnum};

/// `trace rle`.
#[derive(Debug, Args)]
pub struct RleArgs {
    /// The text to encode, or with --decode the code to decode (runs of 3 or more as count
    /// and symbol; a digit or backslash in the data is escaped as \5 or \\).
    #[arg(long, value_name = "TEXT", allow_hyphen_values = true)]
    pub text: String,
    /// Decode --text instead of encoding it.
    #[arg(long)]
    pub decode: bool,
}

/// `trace huffman`.
#[derive(Debug, Args)]
pub struct HuffmanArgs {
    /// The text to code.
    #[arg(long, value_name = "TEXT", allow_hyphen_values = true)]
    pub text: String,
}

/// `trace diff-coding`.
#[derive(Debug, Args)]
pub struct DiffArgs {
    /// The sequence, integers separated by spaces or commas: "100 102 103 101".
    #[arg(long, value_name = "\"V V …\"", value_parser = parse_values, allow_hyphen_values = true)]
    pub values: Ints,
}

/// `trace quantize`. Its pixel format is given as `--format rgb565` (the default, the one
/// high-colour format), beside the output format of every trace (`--format json`).
#[derive(Debug, Args)]
pub struct QuantizeArgs {
    /// The true-colour pixel, integers 0–255.
    #[arg(long, value_name = "R,G,B", value_parser = parse_rgb8, allow_hyphen_values = true)]
    pub rgb: [i64; 3],
}

/// `trace dct`.
#[derive(Debug, Args)]
pub struct DctArgs {
    /// The 8×8 block: 64 integers 0–255, rows first, separated by spaces or commas.
    #[arg(long, value_name = "\"64 integers\"", value_parser = parse_block, allow_hyphen_values = true)]
    pub block: Ints,
    /// The JPEG quality 1–100 (50: the luminance table as printed).
    #[arg(long, value_name = "Q", default_value = "50", value_parser = parse_quality, allow_hyphen_values = true)]
    pub quality: i64,
}

/// `trace blend`.
// The field docs are the command's help text: the OpenGL names without backticks.
#[allow(clippy::doc_markdown)]
#[derive(Debug, Args)]
pub struct BlendArgs {
    /// The source colour (the incoming fragment), four numbers in [0, 1].
    #[arg(long, value_name = "R,G,B,A", value_parser = parse_rgba, allow_hyphen_values = true)]
    pub src: Rgba,
    /// The destination colour (in the framebuffer).
    #[arg(long, value_name = "R,G,B,A", value_parser = parse_rgba, allow_hyphen_values = true)]
    pub dst: Rgba,
    /// The source factor: ZERO, ONE, SRC_COLOR, ONE_MINUS_SRC_COLOR, DST_COLOR,
    /// ONE_MINUS_DST_COLOR, SRC_ALPHA, ONE_MINUS_SRC_ALPHA, DST_ALPHA, ONE_MINUS_DST_ALPHA
    /// (any case, - or _, GL_ optional).
    #[arg(long, value_name = "F", value_parser = parse_factor)]
    pub sfactor: Factor,
    /// The destination factor (the same names).
    #[arg(long, value_name = "F", value_parser = parse_factor)]
    pub dfactor: Factor,
}

/// `--kind` of `trace primitives`.
#[allow(clippy::doc_markdown)]
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum KindArg {
    /// Separate triangles (GL_TRIANGLES).
    List,
    /// A triangle strip.
    Strip,
    /// A triangle fan.
    Fan,
    /// An indexed vertex buffer (glDrawElements).
    Indexed,
}

/// `trace primitives`.
#[derive(Debug, Args)]
pub struct PrimitivesArgs {
    /// How the triangles are sent.
    #[arg(long, value_enum)]
    pub kind: KindArg,
    /// The number of triangles N (1–1000).
    #[arg(long, value_name = "N", value_parser = parse_count)]
    pub triangles: u32,
    /// Bytes per vertex.
    #[arg(long, value_name = "B", default_value = "32", value_parser = parse_count)]
    pub vertex_bytes: u32,
    /// Bytes per index.
    #[arg(long, value_name = "B", default_value = "4", value_parser = parse_count)]
    pub index_bytes: u32,
}

/// `--scene` of `trace passes`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum PassSceneArg {
    /// Opaque first, transparent back to front, beside the wrong order; a billboard.
    Transparency,
    /// The mirror: stencil mask, reflected scene inside it, the mirror and the scene.
    StencilMirror,
    /// Motion blur with two ping-pong buffers.
    MotionBlur,
    /// Antialiasing by jittered rendering and accumulation.
    Accumulation,
}

/// `trace passes`.
#[derive(Debug, Args)]
pub struct PassesArgs {
    /// The scene.
    #[arg(long, value_enum, default_value = "transparency")]
    pub scene: PassSceneArg,
    /// Width and height of each image in pixels (16–512).
    #[arg(long, value_name = "N", default_value = "96", value_parser = parse_count)]
    pub size: u32,
}

/// Integers of a list flag.
#[derive(Debug, Clone)]
pub struct Ints(pub Vec<i64>);

/// Four exact numbers.
#[derive(Debug, Clone)]
pub struct Rgba(pub [cg_core::Rational; 4]);

fn parse_values(s: &str) -> Result<Ints, NumberError> {
    let m = i128::from(diff::MAX_VALUE);
    int_list(s, -m, m).map(Ints)
}

fn parse_block(s: &str) -> Result<Ints, NumberError> {
    int_list(s, i128::from(i64::MIN), i128::from(i64::MAX)).map(Ints)
}

fn parse_quality(s: &str) -> Result<i64, NumberError> {
    integer(s, 1, 100).map(|n| n as i64)
}

fn parse_count(s: &str) -> Result<u32, NumberError> {
    integer(s, 0, i128::from(u32::MAX)).map(|n| n as u32)
}

fn parse_rgb8(s: &str) -> Result<[i64; 3], NumberError> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(NumberError::new(
            format!(
                "expected R,G,B (three integers 0–255), got {} parts",
                parts.len()
            ),
            format!(
                "erwartet wird R,G,B (drei ganze Zahlen 0–255), angegeben sind {} Teile",
                parts.len()
            ),
        ));
    }
    let mut out = [0i64; 3];
    for (o, p) in out.iter_mut().zip(parts) {
        *o = integer(p, 0, 255)? as i64;
    }
    Ok(out)
}

fn parse_rgba(s: &str) -> Result<Rgba, NumberError> {
    let v = parse_numbers(s, 4)?;
    Ok(Rgba([
        v[0].clone(),
        v[1].clone(),
        v[2].clone(),
        v[3].clone(),
    ]))
}

fn parse_factor(s: &str) -> Result<Factor, NumberError> {
    Factor::parse(s).ok_or_else(|| {
        let names: Vec<&str> = Factor::ALL.iter().map(|f| f.name()).collect();
        NumberError::new(
            format!("'{s}' is not a blend factor (one of {})", names.join(", ")),
            format!(
                "'{s}' ist kein Blending-Faktor (einer von {})",
                names.join(", ")
            ),
        )
    })
}

/// Runs `trace rle`.
pub fn rle_command(a: &RleArgs) -> Result<Trace, Failure> {
    let input = rle::RleInput {
        text: a.text.clone(),
        decode: a.decode,
    };
    Ok(rle::rle(&input).map_err(Failure::explained)?.trace)
}

/// Runs `trace huffman`.
pub fn huffman_command(a: &HuffmanArgs) -> Result<Trace, Failure> {
    let input = huffman::HuffmanInput {
        text: a.text.clone(),
    };
    Ok(huffman::huffman(&input).map_err(Failure::explained)?.trace)
}

/// Runs `trace diff-coding`.
pub fn diff_command(a: &DiffArgs) -> Result<Trace, Failure> {
    let input = diff::DiffInput {
        values: a.values.0.clone(),
    };
    Ok(diff::diff(&input).map_err(Failure::explained)?.trace)
}

/// Runs `trace quantize`.
pub fn quantize_command(a: &QuantizeArgs) -> Result<Trace, Failure> {
    let input = quantize::QuantizeInput { rgb: a.rgb };
    Ok(quantize::quantize(&input)
        .map_err(Failure::explained)?
        .trace)
}

/// Runs `trace dct`.
pub fn dct_command(a: &DctArgs) -> Result<Trace, Failure> {
    let input = dct::DctInput {
        block: a.block.0.clone(),
        quality: a.quality,
    };
    Ok(dct::dct(&input).map_err(Failure::explained)?.trace)
}

/// Runs `trace blend`.
pub fn blend_command(a: &BlendArgs) -> Result<Trace, Failure> {
    let input = blend::BlendInput {
        src: a.src.0.clone(),
        dst: a.dst.0.clone(),
        sfactor: a.sfactor,
        dfactor: a.dfactor,
    };
    Ok(blend::blend(&input).map_err(Failure::explained)?.trace)
}

/// Runs `trace passes`: the 3D renderer's passes of a scene, one step each.
pub fn passes_command(a: &PassesArgs) -> Result<Trace, Failure> {
    let input = blend::PassesInput {
        scene: match a.scene {
            PassSceneArg::Transparency => blend::PassScene::Transparency,
            PassSceneArg::StencilMirror => blend::PassScene::StencilMirror,
            PassSceneArg::MotionBlur => blend::PassScene::MotionBlur,
            PassSceneArg::Accumulation => blend::PassScene::Accumulation,
        },
        size: a.size,
    };
    Ok(blend::passes(&input).map_err(Failure::explained)?.trace)
}

/// Runs `trace primitives`.
pub fn primitives_command(a: &PrimitivesArgs) -> Result<Trace, Failure> {
    let input = blend::PrimitivesInput {
        kind: match a.kind {
            KindArg::List => PrimitiveKind::List,
            KindArg::Strip => PrimitiveKind::Strip,
            KindArg::Fan => PrimitiveKind::Fan,
            KindArg::Indexed => PrimitiveKind::Indexed,
        },
        triangles: a.triangles,
        vertex_bytes: a.vertex_bytes,
        index_bytes: a.index_bytes,
    };
    Ok(blend::primitives(&input).map_err(Failure::explained)?.trace)
}
