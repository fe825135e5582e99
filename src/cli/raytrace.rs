//! The `trace` commands of the chapter "Ray tracing": `point-in-polygon`, `slab`,
//! `intersect`, `octree` and `ray-tree`, and the ray-traced `render` and `bench`.

use super::Failure;
use super::numbers::{NumberError, parse_numbers};
use cg_core::Explain;
use cg_core::raytrace::{intersect, octree, polygon, raysum, slab};
use cg_core::{Rational, Trace};
use clap::Args;
use std::path::PathBuf;

/// Three exact numbers `X,Y,Z`.
#[derive(Debug, Clone)]
pub struct Point3(pub Vec<Rational>);

/// Points `X,Y,Z X,Y,Z …`.
#[derive(Debug, Clone)]
pub struct Points3(pub Vec<Vec<Rational>>);

/// Parses `X,Y,Z`.
pub fn parse_point3(s: &str) -> Result<Point3, NumberError> {
    parse_numbers(s, 3).map(Point3)
}

/// Parses `N` comma-separated exact numbers.
fn parse_n(s: &str, n: usize) -> Result<Vec<Rational>, NumberError> {
    parse_numbers(s, n)
}

/// Parses `X0,Y0,Z0,X1,Y1,Z1`.
pub fn parse_box(s: &str) -> Result<Point3, NumberError> {
    parse_n(s, 6).map(Point3)
}

/// Parses `CX,CY,CZ,R`.
pub fn parse_sphere(s: &str) -> Result<Point3, NumberError> {
    parse_n(s, 4).map(Point3)
}

/// Parses `PX,PY,PZ,NX,NY,NZ`.
pub fn parse_plane(s: &str) -> Result<Point3, NumberError> {
    parse_n(s, 6).map(Point3)
}

/// Parses the ten coefficients of a quadric.
pub fn parse_quadric(s: &str) -> Result<Point3, NumberError> {
    parse_n(s, 10).map(Point3)
}

/// Parses `X,Y,Z X,Y,Z …`.
pub fn parse_points3(s: &str) -> Result<Points3, NumberError> {
    let tokens: Vec<&str> = s.split_whitespace().collect();
    tokens
        .iter()
        .enumerate()
        .map(|(i, t)| {
            parse_numbers(t, 3).map_err(|e| NumberError {
                en: format!("vertex {}: {}", i + 1, e.en),
                de: format!("Eckpunkt {}: {}", i + 1, e.de),
            })
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Points3)
}

/// The ray `R(α) = V + α r` of `slab`, `intersect` and `octree`.
#[derive(Debug, Args)]
pub struct RayArgs {
    /// The ray's origin V.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_point3, allow_hyphen_values = true)]
    pub origin: Point3,
    /// The ray's direction r.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_point3, allow_hyphen_values = true)]
    pub direction: Point3,
}

impl RayArgs {
    /// The origin and the direction in floating point (for the octree's walk).
    fn floats(&self) -> ([f64; 3], [f64; 3]) {
        let f = |p: &Point3| [p.0[0].to_f64(), p.0[1].to_f64(), p.0[2].to_f64()];
        (f(&self.origin), f(&self.direction))
    }
}

/// `trace point-in-polygon`.
#[derive(Debug, Args)]
pub struct PointInPolygonArgs {
    /// The polygon's vertices in 3D, in order: "X,Y,Z X,Y,Z …" (at least three, not on one line).
    #[arg(long, value_name = "\"X,Y,Z X,Y,Z …\"", value_parser = parse_points3, allow_hyphen_values = true)]
    pub polygon: Points3,
    /// The point S (in the polygon's plane; it is projected along the dropped axis).
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_point3, allow_hyphen_values = true)]
    pub point: Point3,
}

/// `trace slab`.
#[derive(Debug, Args)]
pub struct SlabArgs {
    /// The box: its smallest and its largest corner.
    #[arg(long = "box", value_name = "X0,Y0,Z0,X1,Y1,Z1", value_parser = parse_box, allow_hyphen_values = true)]
    pub bounds: Point3,
    /// The ray.
    #[command(flatten)]
    pub ray: RayArgs,
    // The help text writes the course's symbols as they are printed, without backticks.
    #[allow(clippy::doc_markdown)]
    /// Teaching mode: compute the misprinted α_max ← max{…} and show the false hit.
    #[arg(long)]
    pub pitfall: bool,
}

/// `trace intersect`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("surface").required(true).args(["sphere", "plane", "triangle", "polygon", "quadric"])))]
pub struct IntersectArgs {
    /// The ray.
    #[command(flatten)]
    pub ray: RayArgs,
    /// A sphere: centre and radius.
    #[arg(long, value_name = "CX,CY,CZ,R", value_parser = parse_sphere, allow_hyphen_values = true)]
    pub sphere: Option<Point3>,
    /// A plane: a point and the normal.
    #[arg(long, value_name = "PX,PY,PZ,NX,NY,NZ", value_parser = parse_plane, allow_hyphen_values = true)]
    pub plane: Option<Point3>,
    /// A triangle.
    #[arg(long, value_name = "\"X,Y,Z X,Y,Z X,Y,Z\"", value_parser = parse_points3, allow_hyphen_values = true)]
    pub triangle: Option<Points3>,
    /// A planar polygon (the plane hit, then point in polygon).
    #[arg(long, value_name = "\"X,Y,Z X,Y,Z …\"", value_parser = parse_points3, allow_hyphen_values = true)]
    pub polygon: Option<Points3>,
    /// A quadric F = A x² + B y² + C z² + D xy + E yz + F xz + G x + H y + I z + J.
    #[arg(long, value_name = "A,B,C,D,E,F,G,H,I,J", value_parser = parse_quadric, allow_hyphen_values = true)]
    pub quadric: Option<Point3>,
}

/// `trace octree`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("source").required(true).args(["scene", "mesh"])))]
pub struct OctreeArgs {
    /// A built-in scene (cube, sphere, icosphere, torus, plane, table, teapot, bench).
    #[arg(long, value_name = "NAME")]
    pub scene: Option<String>,
    /// A mesh file (.obj or .off), centred and scaled to extent 2.
    #[arg(long, value_name = "FILE")]
    pub mesh: Option<PathBuf>,
    /// The ray.
    #[command(flatten)]
    pub ray: RayArgs,
}

/// `trace ray-tree`: the intensity of a ray tree given by its nodes.
#[derive(Debug, Args)]
pub struct RayTreeArgs {
    /// A hit of the tree: "PATH=LOCAL,KS,KT" with PATH empty for the primary ray's hit, r for
    /// the reflected ray's, t for the transmitted ray's, rt, tr, … below them. Repeat the flag.
    #[arg(
        long = "node",
        value_name = "PATH=LOCAL,KS,KT",
        required = true,
        allow_hyphen_values = true
    )]
    pub nodes: Vec<String>,
    /// The background intensity of a ray that hits nothing.
    #[arg(long, value_name = "B", value_parser = super::foundations::parse_exact, default_value = "0", allow_hyphen_values = true)]
    pub background: Rational,
}

/// Runs `trace point-in-polygon`.
pub fn point_in_polygon_command(a: &PointInPolygonArgs) -> Result<Trace, Failure> {
    let input = polygon::PolygonInput {
        polygon: a.polygon.0.clone(),
        point: a.point.0.clone(),
    };
    Ok(polygon::point_in_polygon(&input)
        .map_err(Failure::explained)?
        .trace)
}

/// Runs `trace slab`.
pub fn slab_command(a: &SlabArgs) -> Result<Trace, Failure> {
    let b = &a.bounds.0;
    let input = slab::SlabInput {
        min: b[..3].to_vec(),
        max: b[3..].to_vec(),
        origin: a.ray.origin.0.clone(),
        direction: a.ray.direction.0.clone(),
        pitfall: a.pitfall,
    };
    Ok(slab::slab(&input).map_err(Failure::explained)?.trace)
}

/// Runs `trace intersect`.
pub fn intersect_command(a: &IntersectArgs) -> Result<Trace, Failure> {
    use intersect::Surface;
    let surface = match (&a.sphere, &a.plane, &a.triangle, &a.polygon, &a.quadric) {
        (Some(s), _, _, _, _) => Surface::Sphere {
            center: s.0[..3].to_vec(),
            radius: s.0[3].clone(),
        },
        (None, Some(p), _, _, _) => Surface::Plane {
            point: p.0[..3].to_vec(),
            normal: p.0[3..].to_vec(),
        },
        (None, None, Some(t), _, _) => Surface::Triangle {
            vertices: t.0.clone(),
        },
        (None, None, None, Some(p), _) => Surface::Polygon {
            vertices: p.0.clone(),
        },
        (None, None, None, None, Some(q)) => Surface::Quadric {
            coefficients: q.0.clone(),
        },
        _ => {
            return Err(Failure::refused(
                "give --sphere, --plane, --triangle, --polygon or --quadric",
                "--sphere, --plane, --triangle, --polygon oder --quadric angeben",
            ));
        }
    };
    let input = intersect::IntersectInput {
        origin: a.ray.origin.0.clone(),
        direction: a.ray.direction.0.clone(),
        surface,
    };
    Ok(intersect::intersect(&input)
        .map_err(Failure::explained)?
        .trace)
}

/// Runs `trace octree`.
pub fn octree_command(a: &OctreeArgs) -> Result<Trace, Failure> {
    let scene = match (&a.scene, &a.mesh) {
        (Some(name), _) => {
            cg_core::render::scene::preset_scene(name).map_err(Failure::explained)?
        }
        (None, Some(path)) => {
            let mesh = super::render::load_mesh(path)?;
            let fit = mesh.fit_to_extent_2();
            cg_core::render::Scene::single(mesh, fit, cg_core::render::scene::default_light())
        }
        (None, None) => {
            return Err(Failure::refused(
                "give --scene NAME or --mesh FILE",
                "--scene NAME oder --mesh DATEI angeben",
            ));
        }
    };
    let (origin, direction) = a.ray.floats();
    let dir = glam::DVec3::from_array(direction);
    if dir == glam::DVec3::ZERO {
        return Err(Failure::core(
            cg_core::raytrace::RayError::ZeroDirection.message(),
        ));
    }
    let tris =
        cg_core::raytrace::accel::SceneTriangles::from_scene(&scene).map_err(Failure::explained)?;
    let tree = octree::Octree::build(&tris.tris);
    let ray = cg_core::raytrace::Ray {
        origin: glam::DVec3::from_array(origin).as_vec3(),
        dir: dir.as_vec3(),
    };
    let input = serde_json::json!({
        "scene": a.scene,
        "mesh": a.mesh.as_ref().map(|p| p.display().to_string()),
        "origin": origin,
        "direction": direction,
    });
    Ok(tree.trace(&ray, false, input).trace)
}

/// Runs `trace ray-tree`.
pub fn ray_tree_command(a: &RayTreeArgs) -> Result<Trace, Failure> {
    let mut nodes = Vec::new();
    for text in &a.nodes {
        let Some((path, values)) = text.split_once('=') else {
            return Err(Failure::refused(
                format!("--node '{text}': write PATH=LOCAL,KS,KT (PATH empty for the root)"),
                format!("--node '{text}': PATH=LOKAL,KS,KT schreiben (PATH leer für die Wurzel)"),
            ));
        };
        let v = parse_numbers(values, 3).map_err(|e| {
            Failure::refused(
                format!("--node '{text}': {}", e.en),
                format!("--node '{text}': {}", e.de),
            )
        })?;
        nodes.push(raysum::RayNode {
            path: path.trim().to_string(),
            local: v[0].clone(),
            ks: v[1].clone(),
            kt: v[2].clone(),
        });
    }
    let input = raysum::RaySumInput {
        nodes,
        background: a.background.clone(),
    };
    Ok(raysum::ray_sum(&input).map_err(Failure::explained)?.trace)
}
