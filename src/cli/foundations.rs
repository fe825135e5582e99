//! The `trace` commands of the chapter "Foundations and transformations": `vector`, `plane`,
//! `basis`, `snell`, `lens`, `transform`, `normal-transform` and `scene-graph`.

use super::Failure;
use super::numbers::{NumberError, exact, parse_real};
use cg_core::foundations::{basis, optics, plane, scene_graph, transform, vector};
use cg_core::{Rational, Trace};
use clap::{Args, ValueEnum};

/// Comma-separated exact numbers (a vector; the core checks its dimension).
#[derive(Debug, Clone)]
pub struct Numbers(pub Vec<Rational>);

/// Vectors separated by semicolons.
#[derive(Debug, Clone)]
pub struct Vectors(pub Vec<Vec<Rational>>);

/// Comma-separated exact numbers, any count (the core checks the dimension).
pub fn parse_exact_list(s: &str) -> Result<Numbers, NumberError> {
    exact_list(s).map(Numbers)
}

fn exact_list(s: &str) -> Result<Vec<Rational>, NumberError> {
    s.split(',').map(exact).collect()
}

/// One exact number (a value parser).
pub fn parse_exact(s: &str) -> Result<Rational, NumberError> {
    exact(s)
}

/// `X,Y[,Z];X,Y[,Z];…`: vectors separated by semicolons.
pub fn parse_vector_list(s: &str) -> Result<Vectors, NumberError> {
    let list: Result<Vec<Vec<Rational>>, NumberError> = s
        .split(';')
        .map(str::trim)
        .filter(|t| !t.is_empty())
        .enumerate()
        .map(|(i, t)| {
            exact_list(t).map_err(|e| NumberError {
                en: format!("vector {}: {}", i + 1, e.en),
                de: format!("Vektor {}: {}", i + 1, e.de),
            })
        })
        .collect();
    list.map(Vectors)
}

/// `--op` of `trace vector`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum VectorOpArg {
    /// u·v.
    Dot,
    /// u×v (2D: of (x, y, 0)).
    Cross,
    /// The enclosed angle in degrees.
    Angle,
    /// The parallelogram area |u×v|.
    Area,
    /// |u|.
    Norm,
    /// u/|u|.
    Normalize,
    /// (v·n̂)n̂, with --v and --n.
    Project,
    /// 2(v·n̂)n̂ − v, with --v and --n.
    Reflect,
    /// Linear independence of --u --v [--w] by the determinant.
    Independent,
}

impl From<VectorOpArg> for vector::VectorOp {
    fn from(op: VectorOpArg) -> Self {
        use vector::VectorOp as V;
        match op {
            VectorOpArg::Dot => V::Dot,
            VectorOpArg::Cross => V::Cross,
            VectorOpArg::Angle => V::Angle,
            VectorOpArg::Area => V::Area,
            VectorOpArg::Norm => V::Norm,
            VectorOpArg::Normalize => V::Normalize,
            VectorOpArg::Project => V::Project,
            VectorOpArg::Reflect => V::Reflect,
            VectorOpArg::Independent => V::Independent,
        }
    }
}

/// `trace vector`.
#[derive(Debug, Args)]
pub struct VectorArgs {
    /// The operation.
    #[arg(long, value_enum)]
    pub op: VectorOpArg,
    /// The vector u (X,Y or X,Y,Z).
    #[arg(long, value_name = "X,Y[,Z]", value_parser = parse_exact_list, allow_hyphen_values = true)]
    pub u: Option<Numbers>,
    /// The vector v.
    #[arg(long, value_name = "X,Y[,Z]", value_parser = parse_exact_list, allow_hyphen_values = true)]
    pub v: Option<Numbers>,
    /// The vector w (independence of three vectors).
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_exact_list, allow_hyphen_values = true)]
    pub w: Option<Numbers>,
    /// The direction n (projection and reflection).
    #[arg(long, value_name = "X,Y[,Z]", value_parser = parse_exact_list, allow_hyphen_values = true)]
    pub n: Option<Numbers>,
}

/// `trace plane`: give --point with --r1 and --r2, or --point with --normal, or --normal
/// with --d.
#[derive(Debug, Args)]
pub struct PlaneArgs {
    /// A point p of the plane.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_exact_list, allow_hyphen_values = true)]
    pub point: Option<Numbers>,
    /// The first direction of the parametric form.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_exact_list, allow_hyphen_values = true)]
    pub r1: Option<Numbers>,
    /// The second direction of the parametric form.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_exact_list, allow_hyphen_values = true)]
    pub r2: Option<Numbers>,
    /// The normal n.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_exact_list, allow_hyphen_values = true)]
    pub normal: Option<Numbers>,
    /// With --normal: the plane n·x = D (for a unit n the Hesse normal form).
    #[arg(long, value_name = "D", value_parser = parse_exact, allow_hyphen_values = true)]
    pub d: Option<Rational>,
}

/// `trace basis`.
#[derive(Debug, Args)]
pub struct BasisArgs {
    /// The basis B, its vectors in standard coordinates: "X,Y;X,Y" or "X,Y,Z;X,Y,Z;X,Y,Z".
    #[arg(long, value_name = "X,Y[,Z];…", value_parser = parse_vector_list, allow_hyphen_values = true)]
    pub from: Vectors,
    /// The basis B′, likewise.
    #[arg(long, value_name = "X,Y[,Z];…", value_parser = parse_vector_list, allow_hyphen_values = true)]
    pub to: Vectors,
}

/// `trace snell`.
#[derive(Debug, Args)]
pub struct SnellArgs {
    /// Refractive index of the medium the ray comes from (air ≈ 1).
    #[arg(long, value_name = "N1", value_parser = parse_real, allow_hyphen_values = true)]
    pub n1: f64,
    /// Refractive index of the medium it enters (water ≈ 1.333).
    #[arg(long, value_name = "N2", value_parser = parse_real, allow_hyphen_values = true)]
    pub n2: f64,
    /// The angle of incidence in degrees, from the normal (0–90).
    #[arg(long, value_name = "DEG", value_parser = parse_real, allow_hyphen_values = true)]
    pub angle: f64,
}

/// `trace lens`.
#[derive(Debug, Args)]
pub struct LensArgs {
    /// The focal length f.
    #[arg(long, value_name = "F", value_parser = parse_exact, allow_hyphen_values = true)]
    pub focal: Rational,
    /// The object distance g.
    #[arg(long, value_name = "G", value_parser = parse_exact, allow_hyphen_values = true)]
    pub object: Rational,
}

/// `trace transform`.
#[derive(Debug, Args)]
pub struct TransformArgs {
    /// The product in the written order, e.g. "T(2,0,0) Rz(90) S(2,2,2)"; factors T(x,y,z),
    /// S(x,y,z), Rx(deg), Ry(deg), Rz(deg), R(ax,ay,az,deg).
    #[arg(long, value_name = "\"F F …\"", allow_hyphen_values = true)]
    pub ops: String,
    /// The point X,Y,Z (w = 1) or X,Y,Z,W (W = 0: a vector).
    #[arg(long, value_name = "X,Y,Z[,W]", value_parser = parse_exact_list, allow_hyphen_values = true)]
    pub point: Numbers,
}

/// `trace normal-transform`.
#[derive(Debug, Args)]
pub struct NormalTransformArgs {
    /// The product in the written order, as for `trace transform`.
    #[arg(long, value_name = "\"F F …\"", allow_hyphen_values = true)]
    pub ops: String,
    /// The normal n.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_exact_list, allow_hyphen_values = true)]
    pub normal: Numbers,
}

/// `trace scene-graph`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("graph_source").required(true).args(["scene", "graph"])))]
pub struct SceneGraphArgs {
    /// The scene: table (a top and four legs sharing one leg node), arm (three links) or
    /// bicycle (one wheel node with two parents).
    #[arg(long, value_name = "NAME")]
    pub scene: Option<String>,
    /// A graph of one's own as JSON: {"root": 0, "nodes": [{"name": "arm", "kind":
    /// "transform", "ops": "Rz(90)", "children": [1]}, {"name": "box", "kind": "primitive",
    /// "shape": "cube"}]} (a group is "kind": "group").
    #[arg(long, value_name = "JSON", allow_hyphen_values = true)]
    pub graph: Option<String>,
    /// Show the stack after this operation of the walk (1 = the first push).
    #[arg(long, value_name = "K")]
    pub at: Option<usize>,
}

/// Runs `trace vector`.
pub fn vector_command(a: &VectorArgs) -> Result<Trace, Failure> {
    let input = vector::VectorInput {
        op: a.op.into(),
        u: a.u.clone().map(|n| n.0),
        v: a.v.clone().map(|n| n.0),
        w: a.w.clone().map(|n| n.0),
        n: a.n.clone().map(|n| n.0),
    };
    Ok(vector::vector(&input).map_err(Failure::explained)?.trace)
}

/// Runs `trace plane`.
pub fn plane_command(a: &PlaneArgs) -> Result<Trace, Failure> {
    use plane::PlaneInput;
    let input = match (&a.point, &a.r1, &a.r2, &a.normal, &a.d) {
        (Some(p), Some(r1), Some(r2), None, None) => PlaneInput::Parametric {
            point: p.0.clone(),
            r1: r1.0.clone(),
            r2: r2.0.clone(),
        },
        (Some(p), None, None, Some(n), None) => PlaneInput::PointNormal {
            point: p.0.clone(),
            normal: n.0.clone(),
        },
        (None, None, None, Some(n), Some(d)) => PlaneInput::NormalDistance {
            normal: n.0.clone(),
            d: d.clone(),
        },
        _ => {
            return Err(Failure::refused(
                "give the plane as --point P --r1 R1 --r2 R2, as --point P --normal N, or as --normal N --d D",
                "die Ebene als --point P --r1 R1 --r2 R2, als --point P --normal N oder als --normal N --d D angeben",
            ));
        }
    };
    Ok(plane::plane(&input).map_err(Failure::explained)?.trace)
}

/// Runs `trace basis`.
pub fn basis_command(a: &BasisArgs) -> Result<Trace, Failure> {
    let input = basis::BasisInput {
        from: a.from.0.clone(),
        to: a.to.0.clone(),
    };
    Ok(basis::basis(&input).map_err(Failure::explained)?.trace)
}

/// Runs `trace snell`.
pub fn snell_command(a: &SnellArgs) -> Result<Trace, Failure> {
    let input = optics::SnellInput {
        n1: a.n1,
        n2: a.n2,
        angle: a.angle,
    };
    Ok(optics::snell(&input).map_err(Failure::explained)?.trace)
}

/// Runs `trace lens`.
pub fn lens_command(a: &LensArgs) -> Result<Trace, Failure> {
    let input = optics::LensInput {
        focal: a.focal.clone(),
        object: a.object.clone(),
    };
    Ok(optics::lens(&input).map_err(Failure::explained)?.trace)
}

/// Runs `trace transform`.
pub fn transform_command(a: &TransformArgs) -> Result<Trace, Failure> {
    let input = transform::TransformInput {
        ops: a.ops.clone(),
        point: a.point.0.clone(),
    };
    Ok(transform::transform(&input)
        .map_err(Failure::explained)?
        .trace)
}

/// Runs `trace normal-transform`.
pub fn normal_transform_command(a: &NormalTransformArgs) -> Result<Trace, Failure> {
    let input = transform::NormalInput {
        ops: a.ops.clone(),
        normal: a.normal.0.clone(),
    };
    Ok(transform::normal_transform(&input)
        .map_err(Failure::explained)?
        .trace)
}

/// Runs `trace scene-graph`.
pub fn scene_graph_command(a: &SceneGraphArgs) -> Result<Trace, Failure> {
    let graph = a
        .graph
        .as_deref()
        .map(scene_graph::graph_from_json)
        .transpose()
        .map_err(Failure::explained)?;
    let input = scene_graph::SceneGraphInput {
        scene: a.scene.clone().unwrap_or_else(|| "graph".into()),
        graph,
        at: a.at,
    };
    Ok(scene_graph::run(&input).map_err(Failure::explained)?.trace)
}
