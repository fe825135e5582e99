//! The `trace` commands of the chapter "Textures": `texture`, `mipmap`, `cube-map`, `texgen`
//! and `perspective`, and the texture flags `render` and `bench` share.

use super::Failure;
use super::foundations::parse_exact as exact_arg;
use super::input::read_limited;
use super::numbers::{parse_numbers, parse_real, parse_size, parse_u64};
use cg_core::texture::cube::CubeTable;
use cg_core::texture::traces::{self, PerspectiveFormula, TextureSource};
use cg_core::texture::{Filter, Image, MipMode, Sampler, Wrap};
use cg_core::{Rational, Trace};
use clap::{Args, ValueEnum};
use std::path::{Path, PathBuf};

/// The most bytes of a texture image (PNG or JPEG): 64 MiB.
pub const MAX_IMAGE_BYTES: u64 = 64 << 20;

/// `--filter` of `trace texture`.
#[derive(Debug, Clone, Copy, ValueEnum, PartialEq, Eq)]
pub enum FilterArg {
    /// The texel the sample point falls in.
    Nearest,
    /// The four nearest texel centres, weighted.
    Bilinear,
}

/// `--wrap`.
#[derive(Debug, Clone, Copy, ValueEnum, PartialEq, Eq)]
pub enum WrapArg {
    /// `s − ⌊s⌋`: the texture repeats.
    Repeat,
    /// The texel index is clamped to the edge.
    Clamp,
}

impl From<WrapArg> for Wrap {
    fn from(w: WrapArg) -> Self {
        match w {
            WrapArg::Repeat => Wrap::Repeat,
            WrapArg::Clamp => Wrap::Clamp,
        }
    }
}

/// The wrap flags: `--wrap` for both axes, `--wrap-s`, `--wrap-t` for one.
#[derive(Debug, Args, Clone)]
pub struct WrapArgs {
    /// The wrap of both axes.
    #[arg(long, value_enum, default_value = "repeat")]
    pub wrap: WrapArg,
    /// The wrap of s (overrides --wrap).
    #[arg(long, value_enum)]
    pub wrap_s: Option<WrapArg>,
    /// The wrap of t (overrides --wrap).
    #[arg(long, value_enum)]
    pub wrap_t: Option<WrapArg>,
}

impl WrapArgs {
    /// `(wrap_s, wrap_t)`.
    pub fn pair(&self) -> (Wrap, Wrap) {
        (
            self.wrap_s.unwrap_or(self.wrap).into(),
            self.wrap_t.unwrap_or(self.wrap).into(),
        )
    }
}

/// Reads and decodes a PNG or JPEG texture.
pub fn load_image(path: &Path) -> Result<Image, Failure> {
    let bytes = read_limited(path, MAX_IMAGE_BYTES, ("image", "Bild"))?;
    Image::decode(&bytes).map_err(|e| Failure::file(path, &cg_core::Explain::message(&e)))
}

/// `trace texture`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("source").required(true).args(["texture", "checker"])))]
pub struct TextureArgs {
    /// A PNG or JPEG image (row 0 of the texture is its bottom row as displayed).
    #[arg(long, value_name = "FILE")]
    pub texture: Option<PathBuf>,
    /// An N×N checkerboard: texel (i, j) white when i + j is even, else black.
    #[arg(long, value_name = "N", value_parser = parse_u64)]
    pub checker: Option<u64>,
    /// The texture coordinates.
    #[arg(long, value_name = "S,T", allow_hyphen_values = true, value_parser = parse_st)]
    pub st: [f64; 2],
    /// Nearest or bilinear.
    #[arg(long, value_enum, default_value = "bilinear")]
    pub filter: FilterArg,
    /// The wrap.
    #[command(flatten)]
    pub wrap: WrapArgs,
}

fn parse_st(s: &str) -> Result<[f64; 2], super::numbers::NumberError> {
    let v = super::numbers::parse_floats(s)?;
    match v.as_slice() {
        [a, b] => Ok([*a, *b]),
        _ => Err(super::numbers::NumberError {
            en: format!("expected 2 numbers S,T, got {}", v.len()),
            de: format!("2 Zahlen S,T erwartet, {} erhalten", v.len()),
        }),
    }
}

/// Runs `trace texture`.
pub fn texture_command(a: &TextureArgs) -> Result<Trace, Failure> {
    let (source, img) = match (&a.texture, a.checker) {
        (Some(p), _) => (TextureSource::File(p.display().to_string()), load_image(p)?),
        (None, Some(n)) => (
            TextureSource::Checker(n),
            Image::checker(n).map_err(Failure::explained)?,
        ),
        (None, None) => {
            return Err(Failure::refused(
                "give --texture FILE or --checker N",
                "--texture DATEI oder --checker N angeben",
            ));
        }
    };
    let (wrap_s, wrap_t) = a.wrap.pair();
    let input = traces::SampleInput {
        texture: source,
        s: a.st[0],
        t: a.st[1],
        filter: match a.filter {
            FilterArg::Nearest => Filter::Nearest,
            FilterArg::Bilinear => Filter::Bilinear,
        },
        wrap_s,
        wrap_t,
    };
    Ok(traces::sample(&input, &img)
        .map_err(Failure::explained)?
        .trace)
}

/// `trace mipmap`.
#[derive(Debug, Args)]
pub struct MipmapArgs {
    /// The texture's size in texels.
    #[arg(long, value_name = "W,H", value_parser = parse_size)]
    pub texture_size: [u32; 2],
    /// The pixels that cover the texture along its width.
    #[arg(long, value_name = "P", value_parser = parse_real, allow_hyphen_values = true)]
    pub footprint: f64,
}

/// Runs `trace mipmap`.
pub fn mipmap_command(a: &MipmapArgs) -> Result<Trace, Failure> {
    let input = traces::MipInput {
        texture_size: a.texture_size,
        footprint: a.footprint,
    };
    Ok(traces::mipmap(&input).map_err(Failure::explained)?.trace)
}

/// `--table` of `trace cube-map`.
#[derive(Debug, Clone, Copy, ValueEnum, PartialEq, Eq)]
pub enum TableArg {
    /// OpenGL's table, divided by |m|.
    Opengl,
    /// Pitfall: the printed table, divided by the signed m.
    Printed,
}

/// `trace cube-map`.
#[derive(Debug, Args)]
pub struct CubeMapArgs {
    /// The direction.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_direction, allow_hyphen_values = true)]
    pub direction: Numbers,
    /// The table.
    #[arg(long, value_enum, default_value = "opengl")]
    pub table: TableArg,
}

/// Exact numbers of a flag with a fixed count.
#[derive(Debug, Clone)]
pub struct Numbers(pub Vec<Rational>);

fn parse_direction(s: &str) -> Result<Numbers, super::numbers::NumberError> {
    parse_numbers(s, 3).map(Numbers)
}

fn parse_plane4(s: &str) -> Result<Numbers, super::numbers::NumberError> {
    parse_numbers(s, 4).map(Numbers)
}

/// Runs `trace cube-map`.
pub fn cube_map_command(a: &CubeMapArgs) -> Result<Trace, Failure> {
    let input = traces::CubeInput {
        direction: a.direction.0.clone(),
        table: match a.table {
            TableArg::Opengl => CubeTable::Opengl,
            TableArg::Printed => CubeTable::Printed,
        },
    };
    Ok(traces::cube_map(&input).map_err(Failure::explained)?.trace)
}

/// `trace texgen`.
#[derive(Debug, Args)]
pub struct TexgenArgs {
    /// The plane of s: s = A x + B y + C z + D.
    #[arg(long, value_name = "A,B,C,D", value_parser = parse_plane4, allow_hyphen_values = true)]
    pub plane_s: Numbers,
    /// The plane of t.
    #[arg(long, value_name = "A,B,C,D", value_parser = parse_plane4, allow_hyphen_values = true)]
    pub plane_t: Numbers,
    /// The point in model coordinates.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_direction, allow_hyphen_values = true)]
    pub point: Numbers,
}

/// Runs `trace texgen`.
pub fn texgen_command(a: &TexgenArgs) -> Result<Trace, Failure> {
    let input = traces::TexgenInput {
        plane_s: a.plane_s.0.clone(),
        plane_t: a.plane_t.0.clone(),
        point: a.point.0.clone(),
    };
    Ok(traces::texgen(&input).map_err(Failure::explained)?.trace)
}

/// `--formula` of `trace perspective`.
#[derive(Debug, Clone, Copy, ValueEnum, PartialEq, Eq)]
pub enum FormulaArg {
    /// α = β z1 / ((1−β) z2 + β z1).
    Correct,
    /// Pitfall: the formula printed with an extra division by α z2.
    Printed,
}

/// `trace perspective`.
#[derive(Debug, Args)]
pub struct PerspectiveArgs {
    /// The positive view depth of the first end point.
    #[arg(long, value_name = "Z1", value_parser = exact_arg, allow_hyphen_values = true)]
    pub z1: Rational,
    /// The positive view depth of the second end point.
    #[arg(long, value_name = "Z2", value_parser = exact_arg, allow_hyphen_values = true)]
    pub z2: Rational,
    /// The attribute (e.g. s) at the first end point.
    #[arg(long, value_name = "S1", value_parser = exact_arg, allow_hyphen_values = true)]
    pub s1: Rational,
    /// The attribute at the second end point.
    #[arg(long, value_name = "S2", value_parser = exact_arg, allow_hyphen_values = true)]
    pub s2: Rational,
    /// The screen parameter β in [0, 1].
    #[arg(long, value_name = "B", value_parser = exact_arg, allow_hyphen_values = true)]
    pub beta: Rational,
    /// The formula from β back to α.
    #[arg(long, value_enum, default_value = "correct")]
    pub formula: FormulaArg,
}

/// Runs `trace perspective`.
pub fn perspective_command(a: &PerspectiveArgs) -> Result<Trace, Failure> {
    let input = traces::PerspectiveInput {
        z1: a.z1.clone(),
        z2: a.z2.clone(),
        s1: a.s1.clone(),
        s2: a.s2.clone(),
        beta: a.beta.clone(),
        formula: match a.formula {
            FormulaArg::Correct => PerspectiveFormula::Correct,
            FormulaArg::Printed => PerspectiveFormula::Printed,
        },
    };
    Ok(traces::perspective(&input)
        .map_err(Failure::explained)?
        .trace)
}

/// `--filter` of `render` and `bench`.
#[derive(Debug, Clone, Copy, ValueEnum, PartialEq, Eq)]
pub enum RenderFilterArg {
    /// Nearest texel, no mip-maps.
    Nearest,
    /// Bilinear, no mip-maps.
    Bilinear,
    /// Bilinear on the two nearest mip levels, blended.
    Trilinear,
}

/// The texture flags of `render` and `bench`.
#[derive(Debug, Args, Clone)]
pub struct TextureFlags {
    /// Texture the scene: a PNG or JPEG file, or `checker` (an 8×8 board of 32-texel
    /// squares). Procedural meshes carry texture coordinates; an OBJ its `vt`.
    #[arg(long = "texture", value_name = "FILE|checker")]
    pub texture: Option<String>,
    /// The texture filter.
    #[arg(long = "filter", value_enum, default_value = "trilinear")]
    pub filter: RenderFilterArg,
    /// The wrap of both axes.
    #[arg(long = "wrap", value_enum, default_value = "repeat")]
    pub wrap: WrapArg,
    /// Interpolate the texture coordinates affinely on the screen (wrong under perspective).
    #[arg(long)]
    pub affine: bool,
}

impl TextureFlags {
    /// The sampler the flags choose.
    pub fn sampler(&self) -> Sampler {
        let (filter, mip) = match self.filter {
            RenderFilterArg::Nearest => (Filter::Nearest, MipMode::Off),
            RenderFilterArg::Bilinear => (Filter::Bilinear, MipMode::Off),
            RenderFilterArg::Trilinear => (Filter::Bilinear, MipMode::Linear),
        };
        Sampler {
            filter,
            wrap_s: self.wrap.into(),
            wrap_t: self.wrap.into(),
            mip,
        }
    }

    /// The texture's image, when one is asked for.
    pub fn image(&self) -> Result<Option<Image>, Failure> {
        match self.texture.as_deref() {
            None => Ok(None),
            Some("checker") => Image::checker_scaled(8, 32)
                .map(Some)
                .map_err(Failure::explained),
            Some(path) => load_image(Path::new(path)).map(Some),
        }
    }
}
