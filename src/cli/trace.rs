//! The `trace` command: one algorithm of the course, or a saved trace, printed as a trace.

use super::numbers::{
    NumberError, PointList2, PointList4, parse_colour, parse_floats, parse_int_pair,
    parse_num_pair, parse_point4, parse_points2, parse_points4, parse_real, parse_rect, parse_vec3,
};
use super::render::VertexArgs;
use super::{Failure, OutputArgs, write_output};
use cg_core::Explain;
use cg_core::bresenham::{BresenhamInput, Ties};
use cg_core::phong::{Light, LightKind, Material, Model, PhongInput, Term};
use cg_core::{Lang, Rational, Trace};
use clap::{Args, Subcommand, ValueEnum};
use std::path::PathBuf;

/// `cg-workbench trace`.
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct TraceArgs {
    /// The algorithm to trace.
    #[command(subcommand)]
    pub algorithm: Option<TraceCommand>,
    /// Load a trace saved as JSON and print it again (a regular file of at most 64 MiB).
    #[arg(long, value_name = "FILE")]
    pub load: Option<PathBuf>,
    /// How to print the trace.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The algorithms `trace` can run.
#[derive(Debug, Subcommand)]
pub enum TraceCommand {
    /// Midpoint / Bresenham line rasterisation.
    Bresenham(BresenhamArgs),
    /// Window-to-viewport mapping.
    Wtv(WtvArgs),
    /// Phong lighting at one point, stepped as the hand computation.
    Phong(PhongArgs),
    /// Colour conversion between RGB, CMY, CMYK, HLS, HSV, HSI, XYZ and xyY.
    #[command(alias = "colour")]
    Color(ColorArgs),
    /// Line clipping against a window: outcodes (Cohen–Sutherland with WEC) or Liang–Barsky.
    ClipLine(ClipLineArgs),
    /// Polygon clipping (Sutherland–Hodgman) against a window or a convex polygon.
    ClipPolygon(ClipPolygonArgs),
    /// Clipping of a point, segment or triangle in homogeneous clip space.
    ClipHomogeneous(ClipHomogeneousArgs),
    /// Scanline polygon fill with the edge table (ET) and the active edge table (AET).
    Scanline(ScanlineArgs),
    /// Follow one vertex through model, world, view, clip, NDC and raster coordinates.
    Vertex(VertexArgs),
    /// Vector calculator: dot, cross, angle, area, norm, normalize, project, reflect,
    /// independent.
    Vector(super::foundations::VectorArgs),
    /// A plane in parametric, normal and Hesse normal form.
    Plane(super::foundations::PlaneArgs),
    /// The change-of-basis matrix from B to B′ and its inverse.
    Basis(super::foundations::BasisArgs),
    /// Refraction by Snell's law, total internal reflection and the critical angle.
    Snell(super::foundations::SnellArgs),
    /// The thin lens: image distance and magnification.
    Lens(super::foundations::LensArgs),
    /// A composed transformation applied to a point, e.g. "T(2,0,0) Rz(90) S(2,2,2)".
    Transform(super::foundations::TransformArgs),
    /// A normal transformed with (M⁻¹)ᵀ, beside the wrong M·n.
    NormalTransform(super::foundations::NormalTransformArgs),
    /// The depth-first walk of a scene graph with the matrix stack.
    SceneGraph(super::foundations::SceneGraphArgs),
    /// Point in polygon: drop the dominant axis, count crossings with the positive x axis.
    PointInPolygon(super::raytrace::PointInPolygonArgs),
    /// The slab test (Kay–Kajiya) of a ray against a box, per axis.
    Slab(super::raytrace::SlabArgs),
    /// A ray against a sphere, plane, triangle, polygon or quadric: every α, the nearest hit.
    Intersect(super::raytrace::IntersectArgs),
    /// A ray through the octree of a scene: the cells walked and the tests against brute force.
    Octree(super::raytrace::OctreeArgs),
    // The help text writes the course's symbols as they are printed, without backticks.
    #[allow(clippy::doc_markdown)]
    /// The intensity of a ray tree: I = I_local + k_s I_r + k_t I_t from the leaves up.
    RayTree(super::raytrace::RayTreeArgs),
    /// A texture sampled at (s, t): nearest or bilinear, repeat or clamp per axis.
    Texture(super::texture::TextureArgs),
    /// The mip chain of a texture and the levels a pixel footprint uses (λ = log₂ ρ).
    Mipmap(super::texture::MipmapArgs),
    /// The cube-map face and (s, t) of a direction.
    CubeMap(super::texture::CubeMapArgs),
    /// Object-linear texture coordinates from two planes.
    Texgen(super::texture::TexgenArgs),
    /// Perspective-correct against affine interpolation along an edge.
    Perspective(super::texture::PerspectiveArgs),
    /// Run-length encoding (runs of 3 or more as count and symbol, digits escaped), or
    /// decoding with --decode.
    Rle(super::storage::RleArgs),
    /// Huffman coding: the tree merge by merge, the codes and the encoded length.
    Huffman(super::storage::HuffmanArgs),
    /// Difference coding of a sequence: the first value, then the differences.
    DiffCoding(super::storage::DiffArgs),
    /// True colour to high colour (RGB565) and back by bit replication.
    Quantize(super::storage::QuantizeArgs),
    /// The DCT of an 8×8 block, quantised by the JPEG luminance table, in zig-zag order.
    Dct(super::storage::DctArgs),
    /// Alpha blending dst ← k_src·src + k_dst·dst with the OpenGL factors, per channel.
    #[allow(clippy::doc_markdown)]
    Blend(super::storage::BlendArgs),
    /// The vertices a triangle list, strip, fan or indexed buffer sends for N triangles.
    Primitives(super::storage::PrimitivesArgs),
    /// Framebuffer passes rendered in 3D: transparency, stencil mirror, motion blur, accumulation.
    Passes(super::storage::PassesArgs),
}

/// `trace scanline`.
#[derive(Debug, Args)]
pub struct ScanlineArgs {
    /// The vertices, integers: "X,Y X,Y X,Y ...".
    #[arg(long, value_name = "X,Y X,Y ...", allow_hyphen_values = true)]
    pub polygon: String,
    /// Which pixels count as filled.
    #[arg(long, value_enum, default_value = "half-open")]
    pub rule: RuleArg,
    /// Teaching mode: remove the edges with `y_max = y` after drawing (the wrong order) and
    /// show where that goes wrong.
    #[arg(long)]
    pub remove_after_drawing: bool,
    /// A colour per vertex for Gouraud interpolation: "R,G,B R,G,B ..." in [0, 1].
    #[arg(long, value_name = "R,G,B ...")]
    pub colours: Option<String>,
}

/// `--rule`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum RuleArg {
    /// Spans `⌈s_l⌉ … ⌈s_r⌉ − 1`: the even-odd interior (default).
    HalfOpen,
    /// Every pixel inside or on the boundary.
    Closed,
}

/// `trace color`.
#[derive(Debug, Args)]
pub struct ColorArgs {
    /// The model of --value.
    #[arg(long, value_enum)]
    pub from: ColourModelArg,
    /// The model wanted.
    #[arg(long, value_enum)]
    pub to: ColourModelArg,
    /// The colour in the model's own order: rgb R,G,B; cmyk C,M,Y,K; hls H,L,S; hsv H,S,V;
    /// hsi H,S,I; xyz X,Y,Z; xyy x,y,Y (hues in degrees).
    #[arg(long, value_name = "A,B,C[,D]", allow_hyphen_values = true)]
    pub value: String,
    /// The RGB space of the XYZ conversions: cie-rgb (default), srgb, srgb-linear, or nine
    /// comma-separated entries "m11,m12,...,m33" of an XYZ → RGB matrix.
    #[arg(
        long,
        value_name = "cie-rgb|srgb|srgb-linear|m11,...,m33",
        default_value = "cie-rgb",
        allow_hyphen_values = true
    )]
    pub matrix: String,
    /// Direction of a matrix given by its entries.
    #[arg(long, value_enum, default_value = "xyz-to-rgb")]
    pub matrix_maps: MatrixMapsArg,
    /// How CMYK takes out black.
    #[arg(long, value_enum, default_value = "subtract")]
    pub cmyk: CmykArg,
    /// Clip an RGB computed outside [0, 1] (instead of refusing to go on).
    #[arg(long)]
    pub clip: bool,
}

/// A colour model on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ColourModelArg {
    /// RGB in [0, 1].
    Rgb,
    /// CMY.
    Cmy,
    /// CMYK.
    Cmyk,
    /// HLS (H in degrees).
    Hls,
    /// HSV (H in degrees).
    Hsv,
    /// HSI (H in degrees).
    Hsi,
    /// CIE XYZ.
    Xyz,
    /// CIE xyY.
    Xyy,
}

impl From<ColourModelArg> for cg_core::colour::Model {
    fn from(m: ColourModelArg) -> Self {
        use cg_core::colour::Model;
        match m {
            ColourModelArg::Rgb => Model::Rgb,
            ColourModelArg::Cmy => Model::Cmy,
            ColourModelArg::Cmyk => Model::Cmyk,
            ColourModelArg::Hls => Model::Hls,
            ColourModelArg::Hsv => Model::Hsv,
            ColourModelArg::Hsi => Model::Hsi,
            ColourModelArg::Xyz => Model::Xyz,
            ColourModelArg::Xyy => Model::Xyy,
        }
    }
}

/// `--matrix-maps`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum MatrixMapsArg {
    /// The entries map XYZ to RGB (as the course prints its matrix).
    XyzToRgb,
    /// The entries map RGB to XYZ.
    RgbToXyz,
}

/// `--cmyk`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum CmykArg {
    /// C′ = C − K (Foley).
    Subtract,
    /// C′ = (C − K)/(1 − K).
    Normalised,
}

/// Parses `--matrix`: a name or nine entries.
pub fn parse_matrix(
    s: &str,
    maps: MatrixMapsArg,
) -> Result<cg_core::colour::MatrixChoice, NumberError> {
    use cg_core::colour::{MatrixChoice, MatrixDirection};
    match s.trim().to_ascii_lowercase().as_str() {
        "cie-rgb" | "cie" => return Ok(MatrixChoice::CieRgb),
        "srgb" => return Ok(MatrixChoice::Srgb),
        "srgb-linear" => return Ok(MatrixChoice::SrgbLinear),
        _ => {}
    }
    let v = parse_floats(s).map_err(|e| NumberError {
        en: format!(
            "--matrix: {} (expected cie-rgb, srgb, srgb-linear or nine numbers)",
            e.en
        ),
        de: format!(
            "--matrix: {} (erwartet: cie-rgb, srgb, srgb-linear oder neun Zahlen)",
            e.de
        ),
    })?;
    if v.len() != 9 {
        return Err(NumberError {
            en: format!(
                "--matrix: expected cie-rgb, srgb, srgb-linear or nine comma-separated numbers, got {}",
                v.len()
            ),
            de: format!(
                "--matrix: erwartet: cie-rgb, srgb, srgb-linear oder neun durch Kommas getrennte Zahlen, angegeben sind {}",
                v.len()
            ),
        });
    }
    Ok(MatrixChoice::Custom {
        matrix: [[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]],
        direction: match maps {
            MatrixMapsArg::XyzToRgb => MatrixDirection::XyzToRgb,
            MatrixMapsArg::RgbToXyz => MatrixDirection::RgbToXyz,
        },
    })
}

/// `trace clip-line`.
#[derive(Debug, Args)]
pub struct ClipLineArgs {
    /// The window (default NDC -1,-1,1,1).
    #[arg(long, value_name = "XMIN,YMIN,XMAX,YMAX", value_parser = parse_rect, allow_hyphen_values = true)]
    pub window: Option<[Rational; 4]>,
    /// Start point P1.
    #[arg(long, value_name = "X,Y", value_parser = parse_num_pair, allow_hyphen_values = true)]
    pub from: [Rational; 2],
    /// End point P2.
    #[arg(long, value_name = "X,Y", value_parser = parse_num_pair, allow_hyphen_values = true)]
    pub to: [Rational; 2],
    /// The clipping algorithm.
    #[arg(long, value_enum, default_value = "outcode")]
    pub method: ClipMethodArg,
    /// The order in which outcode bits are written.
    #[arg(long, value_enum, default_value = "lrbt")]
    pub bits: BitsArg,
}

/// `--method` of `clip-line`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ClipMethodArg {
    /// Outcodes with window edge coordinates, edges L, R, B, T (Cohen–Sutherland).
    Outcode,
    /// The parametric algorithm of Liang and Barsky.
    LiangBarsky,
}

/// `--bits`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum BitsArg {
    /// Bits in the order L R B T (default).
    Lrbt,
    /// Bits in the order T B R L (Cohen–Sutherland).
    Tbrl,
}

impl From<BitsArg> for cg_core::clip::BitOrder {
    fn from(b: BitsArg) -> Self {
        match b {
            BitsArg::Lrbt => cg_core::clip::BitOrder::Lrbt,
            BitsArg::Tbrl => cg_core::clip::BitOrder::Tbrl,
        }
    }
}

/// `trace clip-polygon`.
#[derive(Debug, Args)]
pub struct ClipPolygonArgs {
    /// The window (default NDC -1,-1,1,1).
    #[arg(long, value_name = "XMIN,YMIN,XMAX,YMAX", value_parser = parse_rect, allow_hyphen_values = true, conflicts_with = "clip_polygon")]
    pub window: Option<[Rational; 4]>,
    /// A convex clip polygon instead of the window, either vertex order.
    #[arg(long = "clip-polygon", value_name = "\"X,Y X,Y ...\"", value_parser = parse_points2, allow_hyphen_values = true)]
    pub clip_polygon: Option<PointList2>,
    /// The polygon to clip (convex or concave).
    #[arg(long, value_name = "\"X,Y X,Y ...\"", value_parser = parse_points2, allow_hyphen_values = true)]
    pub polygon: PointList2,
    /// How a vertex lying on a clip edge is written when the intersection I coincides with it.
    #[arg(long, value_enum, default_value = "once")]
    pub on_edge: OnEdgeArg,
}

/// `--on-edge`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum OnEdgeArg {
    /// Once (default): out → in with E on the edge outputs E only, in → out with S on the edge
    /// outputs nothing (S is already in the list).
    Once,
    /// As the course writes the loop (what its exam expects): I in every out → in and in → out
    /// case, so such a vertex appears twice in the output list; the polygon and its area are the
    /// same.
    Twice,
}

/// `trace clip-homogeneous`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("primitive").required(true).args(["triangle", "segment", "point"])))]
pub struct ClipHomogeneousArgs {
    /// A triangle in clip coordinates.
    #[arg(long, value_name = "\"X,Y,Z,W X,Y,Z,W X,Y,Z,W\"", value_parser = parse_points4, allow_hyphen_values = true)]
    pub triangle: Option<PointList4>,
    /// A segment in clip coordinates.
    #[arg(long, value_name = "\"X,Y,Z,W X,Y,Z,W\"", value_parser = parse_points4, allow_hyphen_values = true)]
    pub segment: Option<PointList4>,
    /// A point in clip coordinates.
    #[arg(long, value_name = "X,Y,Z,W", value_parser = parse_point4, allow_hyphen_values = true)]
    pub point: Option<[Rational; 4]>,
    /// The order in which outcode bits are written.
    #[arg(long, value_enum, default_value = "lrbt")]
    pub bits: BitsArg,
}

/// `trace bresenham`.
#[derive(Debug, Args)]
pub struct BresenhamArgs {
    /// Start point, integers.
    #[arg(long, value_name = "X,Y", value_parser = parse_int_pair, allow_hyphen_values = true)]
    pub from: [i64; 2],
    /// End point, integers.
    #[arg(long, value_name = "X,Y", value_parser = parse_int_pair, allow_hyphen_values = true)]
    pub to: [i64; 2],
    /// Where a tie d = 0 goes.
    #[arg(long, value_enum, default_value = "ne")]
    pub ties: TiesArg,
}

/// `--ties`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum TiesArg {
    /// d ≥ 0 steps NE (default).
    Ne,
    /// d ≤ 0 steps E.
    E,
}

/// `trace wtv`.
#[derive(Debug, Args)]
pub struct WtvArgs {
    /// The window in world coordinates.
    #[arg(long, value_name = "XMIN,YMIN,XMAX,YMAX", value_parser = parse_rect, allow_hyphen_values = true)]
    pub window: [Rational; 4],
    /// The viewport in device coordinates.
    #[arg(long, value_name = "XMIN,YMIN,XMAX,YMAX", value_parser = parse_rect, allow_hyphen_values = true)]
    pub viewport: [Rational; 4],
    /// A point to map (repeat the flag for more).
    #[arg(long = "point", value_name = "X,Y", value_parser = parse_num_pair, allow_hyphen_values = true)]
    pub points: Vec<[Rational; 2]>,
    /// Raster y axis direction of the viewport.
    #[arg(long, value_enum, default_value = "up")]
    pub y_axis: YAxisArg,
    /// Keep the aspect ratio (letterbox) instead of stretching.
    #[arg(long)]
    pub letterbox: bool,
}

/// `--y-axis`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum YAxisArg {
    /// y grows upwards (mathematics).
    Up,
    /// y grows downwards (screen).
    Down,
}

/// `trace phong`. A colour C is `R,G,B` or one number for grey.
// The field docs are the command's help text, so they name symbols without backticks.
#[allow(clippy::doc_markdown)]
#[derive(Debug, Args)]
pub struct PhongArgs {
    /// The surface point P.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub point: [f64; 3],
    /// The surface normal n (need not be normalised).
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub normal: [f64; 3],
    /// The light's position L; for a directional light the direction towards the light.
    /// Repeat the flag for more lights (at most 16): every light has the same kind and the
    /// same intensities L_a, L_d, L_s.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true, required = true)]
    pub light: Vec<[f64; 3]>,
    /// The kind of light.
    #[arg(long, value_enum, default_value = "point")]
    pub light_type: LightTypeArg,
    /// Spot light: the cone's axis d₀, from the light outwards.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub spot_direction: Option<[f64; 3]>,
    /// Spot light: the exponent e of (d̂₀·d̂)^e.
    #[arg(long, value_name = "E", value_parser = parse_real, allow_hyphen_values = true)]
    pub spot_exponent: Option<f64>,
    /// Spot light: the cut-off angle in degrees, in [0, 90].
    #[arg(long, value_name = "DEG", value_parser = parse_real, allow_hyphen_values = true)]
    pub spot_cutoff: Option<f64>,
    /// The viewer's position V.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub viewer: [f64; 3],
    /// Ambient coefficient k_a.
    #[arg(long, value_name = "C", value_parser = parse_colour, allow_hyphen_values = true)]
    pub ka: Term,
    /// Diffuse coefficient k_d.
    #[arg(long, value_name = "C", value_parser = parse_colour, allow_hyphen_values = true)]
    pub kd: Term,
    /// Specular coefficient k_s.
    #[arg(long, value_name = "C", value_parser = parse_colour, allow_hyphen_values = true)]
    pub ks: Term,
    /// The shininess (Phong exponent) n.
    #[arg(long, value_name = "N", value_parser = parse_real, allow_hyphen_values = true)]
    pub shininess: f64,
    /// Ambient light intensity L_a.
    #[arg(long, value_name = "C", value_parser = parse_colour, allow_hyphen_values = true)]
    pub la: Term,
    /// Diffuse light intensity L_d.
    #[arg(long, value_name = "C", value_parser = parse_colour, allow_hyphen_values = true)]
    pub ld: Term,
    /// Specular light intensity L_s.
    #[arg(long, value_name = "C", value_parser = parse_colour, allow_hyphen_values = true)]
    pub ls: Term,
    /// The lighting model.
    #[arg(long, value_enum, default_value = "phong")]
    pub model: ModelArg,
    /// Keep the specular term where n̂·l̂ ≤ 0 (by default it is dropped).
    #[arg(long)]
    pub keep_unlit_specular: bool,
    /// A spot light's factor scales the whole light, the ambient term included, as the
    /// course's formula does (by default only the diffuse and specular terms).
    #[arg(long)]
    pub spot_scales_ambient: bool,
}

/// `--light-type`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum LightTypeArg {
    /// A point light at --light.
    Point,
    /// A directional light; --light is the direction towards the light.
    Directional,
    /// A spot light at --light with --spot-direction, --spot-exponent and --spot-cutoff.
    Spot,
}

/// `--model`.
#[allow(clippy::doc_markdown)]
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ModelArg {
    /// Phong: cos α = l̂·r̂_v.
    Phong,
    /// Blinn–Phong: cos α = n̂·ĥ with the half vector.
    BlinnPhong,
}

impl PhongArgs {
    /// The core's input, or the one-line reason the flags do not fit together.
    pub fn input(&self) -> Result<PhongInput, Failure> {
        let v = glam::DVec3::from_array;
        let spot_flags = [
            ("--spot-direction", self.spot_direction.is_some()),
            ("--spot-exponent", self.spot_exponent.is_some()),
            ("--spot-cutoff", self.spot_cutoff.is_some()),
        ];
        let kind_at = |p: [f64; 3]| -> Result<LightKind, Failure> {
            Ok(match self.light_type {
                LightTypeArg::Spot => {
                    let (Some(direction), Some(exponent), Some(cutoff_deg)) =
                        (self.spot_direction, self.spot_exponent, self.spot_cutoff)
                    else {
                        let missing: Vec<&str> = spot_flags
                            .iter()
                            .filter(|(_, given)| !given)
                            .map(|(name, _)| *name)
                            .collect();
                        return Err(Failure::refused(
                            format!("--light-type spot needs {}", missing.join(", ")),
                            format!("--light-type spot braucht {}", missing.join(", ")),
                        ));
                    };
                    LightKind::Spot {
                        position: v(p),
                        direction: v(direction),
                        exponent,
                        cutoff_deg,
                    }
                }
                other => {
                    if let Some((name, _)) = spot_flags.iter().find(|(_, given)| *given) {
                        return Err(Failure::refused(
                            format!("{name} is only used with --light-type spot"),
                            format!("{name} gilt nur mit --light-type spot"),
                        ));
                    }
                    if other == LightTypeArg::Directional {
                        LightKind::Directional { direction: v(p) }
                    } else {
                        LightKind::Point { position: v(p) }
                    }
                }
            })
        };
        Ok(PhongInput {
            point: v(self.point),
            normal: v(self.normal),
            viewer: v(self.viewer),
            material: Material {
                ambient: self.ka,
                diffuse: self.kd,
                specular: self.ks,
                shininess: self.shininess,
            },
            lights: self
                .light
                .iter()
                .map(|p| {
                    Ok(Light {
                        kind: kind_at(*p)?,
                        ambient: self.la,
                        diffuse: self.ld,
                        specular: self.ls,
                    })
                })
                .collect::<Result<Vec<_>, Failure>>()?,
            model: match self.model {
                ModelArg::Phong => Model::Phong,
                ModelArg::BlinnPhong => Model::BlinnPhong,
            },
            drop_specular_when_unlit: !self.keep_unlit_specular,
            spot_scales_ambient: self.spot_scales_ambient,
        })
    }
}

/// Runs a parsed `trace` command.
pub fn run_trace(args: &TraceArgs) -> Result<(), Failure> {
    let lang: Lang = args.output.lang.into();
    if args.output.pixel_format() && !matches!(args.algorithm, Some(TraceCommand::Quantize(_))) {
        return Err(Failure::refused(
            "--format rgb565 is the pixel format of 'trace quantize'; a trace prints as text, json, md, csv or tex",
            "--format rgb565 ist das Pixelformat von 'trace quantize'; eine Trace wird als text, json, md, csv oder tex ausgegeben",
        ));
    }
    let trace = match (&args.algorithm, &args.load) {
        (Some(cmd), _) => {
            let trace = trace_command(cmd)?;
            if let Some(quantity) = non_finite(&trace, lang) {
                return Err(Failure::refused(
                    format!(
                        "the input is too large: {quantity} overflows (is not a finite number)"
                    ),
                    format!(
                        "die Eingabe ist zu groß: {quantity} läuft über (ist keine endliche Zahl)"
                    ),
                ));
            }
            trace
        }
        (None, Some(path)) => {
            let bytes = super::input::read_limited(
                path,
                super::input::MAX_TRACE_BYTES,
                ("trace", "Trace"),
            )?;
            let text = String::from_utf8(bytes).map_err(|_| {
                Failure::refused(
                    format!(
                        "{}: not a trace file: the text is not UTF-8",
                        path.display()
                    ),
                    format!(
                        "{}: keine Trace-Datei: der Text ist kein UTF-8",
                        path.display()
                    ),
                )
            })?;
            Trace::from_json(&text).map_err(|e| Failure::file(path, &e.message()))?
        }
        (None, None) => {
            return Err(Failure::refused(
                "name an algorithm (bresenham, wtv, scanline, clip-line, clip-polygon, clip-homogeneous, color, phong, vertex, vector, plane, basis, snell, lens, transform, normal-transform, scene-graph, point-in-polygon, slab, intersect, octree, ray-tree, rle, huffman, diff-coding, quantize, dct, texture, mipmap, cube-map, texgen, perspective, blend, primitives, passes) or --load FILE; see 'cg-workbench trace --help'",
                "einen Algorithmus nennen (bresenham, wtv, scanline, clip-line, clip-polygon, clip-homogeneous, color, phong, vertex, vector, plane, basis, snell, lens, transform, normal-transform, scene-graph, point-in-polygon, slab, intersect, octree, ray-tree, rle, huffman, diff-coding, quantize, dct, texture, mipmap, cube-map, texgen, perspective, blend, primitives, passes) oder --load DATEI; siehe 'cg-workbench trace --help'",
            ));
        }
    };
    let o = &args.output;
    let text = cg_core::export::render(
        &trace,
        o.format().into(),
        o.lang.into(),
        usize::from(o.decimals),
    );
    write_output(o.out.as_deref(), &text)?;
    Ok(())
}

/// Whether a value is or holds NaN or an infinity (a number, or one formatted into a text).
fn value_not_finite(v: &cg_core::Value) -> bool {
    use cg_core::Value;
    match v {
        Value::Num(x) => !x.is_finite(),
        Value::Text(t) => t.contains("NaN") || t.contains('∞'),
        Value::List(items) => items.iter().any(value_not_finite),
        Value::Formula(_) => {
            let t = v.format(cg_core::value::Formula::DECIMALS);
            t.contains("NaN") || t.contains('∞')
        }
        Value::None | Value::Bool(_) | Value::Int(_) | Value::Frac(_) | Value::LongFrac(_) => false,
    }
}

/// The first quantity of `trace` that is NaN or infinite, named as the trace names it (its
/// column, variable or message argument), or `None` when every number is finite. Finite
/// input can overflow in floating point (`1e308 · 2`); such a result is refused, not printed.
pub fn non_finite(trace: &Trace, lang: Lang) -> Option<String> {
    let tables = std::iter::once(&trace.table)
        .chain(&trace.tables)
        .chain(trace.steps.iter().flat_map(|s| &s.tables));
    for table in tables {
        for row in &table.rows {
            for (i, (column, cell)) in table.columns.iter().zip(&row.cells).enumerate() {
                if value_not_finite(cell) {
                    let label = cg_core::i18n::text(&column.label, lang);
                    // A row named by its leading words (`clip`; `XYZ → RGB`, `R`) names the
                    // quantity with its column.
                    let names: Vec<&str> = row.cells[..i]
                        .iter()
                        .map_while(|c| match c {
                            cg_core::Value::Text(t) if !t.trim().is_empty() => Some(t.trim()),
                            _ => None,
                        })
                        .take(2)
                        .collect();
                    return Some(if names.is_empty() {
                        label
                    } else {
                        format!("{label} ({})", names.join(", "))
                    });
                }
            }
        }
    }
    for step in &trace.steps {
        if let Some(v) = step.vars.iter().find(|v| value_not_finite(&v.value)) {
            return Some(v.name.clone());
        }
    }
    let messages = trace
        .summary
        .iter()
        .chain(trace.steps.iter().map(|s| &s.message));
    for m in messages {
        if let Some((name, _)) = m.args.iter().find(|(_, v)| value_not_finite(v)) {
            return Some(name.clone());
        }
    }
    None
}

fn trace_command(cmd: &TraceCommand) -> Result<Trace, Failure> {
    match cmd {
        TraceCommand::Bresenham(a) => {
            let input = BresenhamInput {
                from: a.from,
                to: a.to,
                ties: match a.ties {
                    TiesArg::Ne => Ties::Ne,
                    TiesArg::E => Ties::E,
                },
            };
            cg_core::bresenham::bresenham(&input)
                .map(|b| b.trace)
                .map_err(Failure::explained)
        }
        TraceCommand::Wtv(a) => {
            let input = cg_core::wtv::WtvInput {
                window: a.window.clone(),
                viewport: a.viewport.clone(),
                points: a.points.clone(),
                y_axis: match a.y_axis {
                    YAxisArg::Up => cg_core::wtv::YAxis::Up,
                    YAxisArg::Down => cg_core::wtv::YAxis::Down,
                },
                letterbox: a.letterbox,
            };
            cg_core::wtv::wtv(&input)
                .map(|w| w.trace)
                .map_err(Failure::explained)
        }
        TraceCommand::Phong(a) => {
            let input = a.input()?;
            cg_core::phong::phong(&input)
                .map(|p| p.trace)
                .map_err(Failure::explained)
        }
        TraceCommand::Color(a) => {
            use cg_core::colour::{CmykRule, ColourInput, OutOfGamut};
            let value = parse_floats(&a.value).map_err(|e| {
                Failure::refused(format!("--value: {}", e.en), format!("--value: {}", e.de))
            })?;
            let input = ColourInput {
                from: a.from.into(),
                to: a.to.into(),
                value,
                matrix: parse_matrix(&a.matrix, a.matrix_maps)?,
                cmyk: match a.cmyk {
                    CmykArg::Subtract => CmykRule::Subtract,
                    CmykArg::Normalised => CmykRule::Normalised,
                },
                out_of_gamut: if a.clip {
                    OutOfGamut::Clip
                } else {
                    OutOfGamut::Refuse
                },
            };
            cg_core::colour::convert(&input)
                .map(|c| c.trace)
                .map_err(Failure::explained)
        }
        TraceCommand::ClipLine(a) => clip_line_command(a),
        TraceCommand::ClipPolygon(a) => clip_polygon_command(a),
        TraceCommand::ClipHomogeneous(a) => clip_homogeneous_command(a),
        TraceCommand::Scanline(a) => scanline_command(a),
        TraceCommand::Vertex(a) => super::render::trace_vertex(a),
        TraceCommand::Vector(a) => super::foundations::vector_command(a),
        TraceCommand::Plane(a) => super::foundations::plane_command(a),
        TraceCommand::Basis(a) => super::foundations::basis_command(a),
        TraceCommand::Snell(a) => super::foundations::snell_command(a),
        TraceCommand::Lens(a) => super::foundations::lens_command(a),
        TraceCommand::Transform(a) => super::foundations::transform_command(a),
        TraceCommand::NormalTransform(a) => super::foundations::normal_transform_command(a),
        TraceCommand::SceneGraph(a) => super::foundations::scene_graph_command(a),
        TraceCommand::PointInPolygon(a) => super::raytrace::point_in_polygon_command(a),
        TraceCommand::Slab(a) => super::raytrace::slab_command(a),
        TraceCommand::Intersect(a) => super::raytrace::intersect_command(a),
        TraceCommand::Octree(a) => super::raytrace::octree_command(a),
        TraceCommand::RayTree(a) => super::raytrace::ray_tree_command(a),
        TraceCommand::Texture(a) => super::texture::texture_command(a),
        TraceCommand::Mipmap(a) => super::texture::mipmap_command(a),
        TraceCommand::CubeMap(a) => super::texture::cube_map_command(a),
        TraceCommand::Texgen(a) => super::texture::texgen_command(a),
        TraceCommand::Perspective(a) => super::texture::perspective_command(a),
        TraceCommand::Rle(a) => super::storage::rle_command(a),
        TraceCommand::Huffman(a) => super::storage::huffman_command(a),
        TraceCommand::DiffCoding(a) => super::storage::diff_command(a),
        TraceCommand::Quantize(a) => super::storage::quantize_command(a),
        TraceCommand::Dct(a) => super::storage::dct_command(a),
        TraceCommand::Blend(a) => super::storage::blend_command(a),
        TraceCommand::Primitives(a) => super::storage::primitives_command(a),
        TraceCommand::Passes(a) => super::storage::passes_command(a),
    }
}

fn ndc_rect() -> [Rational; 4] {
    cg_core::clip::Window::NDC.rect()
}

fn clip_line_command(a: &ClipLineArgs) -> Result<Trace, Failure> {
    let input = cg_core::clip::LineClipInput {
        window: a.window.clone().unwrap_or_else(ndc_rect),
        from: a.from.clone(),
        to: a.to.clone(),
        method: match a.method {
            ClipMethodArg::Outcode => cg_core::clip::LineMethod::Outcode,
            ClipMethodArg::LiangBarsky => cg_core::clip::LineMethod::LiangBarsky,
        },
        bits: a.bits.into(),
    };
    cg_core::clip::clip_line(&input)
        .map(|c| c.trace)
        .map_err(Failure::explained)
}

fn clip_polygon_command(a: &ClipPolygonArgs) -> Result<Trace, Failure> {
    let clip = match &a.clip_polygon {
        Some(p) => cg_core::clip::ClipRegion::Convex(p.0.clone()),
        None => cg_core::clip::ClipRegion::Window(a.window.clone().unwrap_or_else(ndc_rect)),
    };
    let input = cg_core::clip::PolygonClipInput {
        subject: a.polygon.0.clone(),
        clip,
        on_edge: match a.on_edge {
            OnEdgeArg::Once => cg_core::clip::EdgeVertex::Once,
            OnEdgeArg::Twice => cg_core::clip::EdgeVertex::Twice,
        },
    };
    cg_core::clip::clip_polygon(&input)
        .map(|c| c.trace)
        .map_err(Failure::explained)
}

fn clip_homogeneous_command(a: &ClipHomogeneousArgs) -> Result<Trace, Failure> {
    use cg_core::clip::Primitive;
    let exactly = |flag: &str, list: &PointList4, n: usize| -> Result<(), Failure> {
        if list.0.len() == n {
            Ok(())
        } else {
            Err(Failure::refused(
                format!(
                    "--{flag} needs exactly {n} vertices X,Y,Z,W separated by spaces, got {}",
                    list.0.len()
                ),
                format!(
                    "--{flag} braucht genau {n} durch Leerzeichen getrennte Eckpunkte X,Y,Z,W, angegeben sind {}",
                    list.0.len()
                ),
            ))
        }
    };
    let primitive = match (&a.triangle, &a.segment, a.point.clone()) {
        (Some(t), _, _) => {
            exactly("triangle", t, 3)?;
            Primitive::Triangle([t.0[0].clone(), t.0[1].clone(), t.0[2].clone()])
        }
        (None, Some(s), _) => {
            exactly("segment", s, 2)?;
            Primitive::Segment([s.0[0].clone(), s.0[1].clone()])
        }
        (None, None, Some(p)) => Primitive::Point(p),
        (None, None, None) => {
            return Err(Failure::refused(
                "give --triangle, --segment or --point",
                "--triangle, --segment oder --point angeben",
            ));
        }
    };
    let input = cg_core::clip::HomogeneousInput {
        primitive,
        bits: a.bits.into(),
    };
    cg_core::clip::clip_homogeneous(&input)
        .map(|c| c.trace)
        .map_err(Failure::explained)
}

fn scanline_command(a: &ScanlineArgs) -> Result<Trace, Failure> {
    use cg_core::scanline::{Removal, Rule, ScanlineInput, parse_colours, parse_polygon};
    let input_error = |e: cg_core::scanline::ScanlineError| Failure::core(e.message());
    let input = ScanlineInput {
        vertices: parse_polygon(&a.polygon).map_err(input_error)?,
        rule: match a.rule {
            RuleArg::HalfOpen => Rule::HalfOpen,
            RuleArg::Closed => Rule::Closed,
        },
        removal: if a.remove_after_drawing {
            Removal::AfterDrawing
        } else {
            Removal::BeforeDrawing
        },
        colours: a
            .colours
            .as_deref()
            .map(parse_colours)
            .transpose()
            .map_err(input_error)?,
    };
    cg_core::scanline::scanline(&input)
        .map(|s| s.trace)
        .map_err(input_error)
}

/// The command line of a `trace` call, as `exam` writes it into a sheet, run again: the same
/// parser and the same core as `cg-workbench trace …`. `argv` starts with `"trace"`.
pub fn replay(argv: &[String]) -> Result<Trace, Failure> {
    #[derive(Debug, clap::Parser)]
    #[command(name = "trace")]
    struct Replay {
        #[command(subcommand)]
        algorithm: TraceCommand,
    }
    use clap::Parser as _;
    if argv.first().map(String::as_str) != Some("trace") {
        return Err(Failure::refused(
            "the task's command does not start with \"trace\"",
            "der Befehl der Aufgabe beginnt nicht mit \"trace\"",
        ));
    }
    let parsed = Replay::try_parse_from(argv).map_err(|e| {
        let text = e.render().to_string();
        let first = text.lines().next().unwrap_or("").trim().to_string();
        Failure::refused(
            format!("the task's command cannot be run: {first}"),
            format!("der Befehl der Aufgabe lässt sich nicht ausführen: {first}"),
        )
    })?;
    trace_command(&parsed.algorithm)
}
