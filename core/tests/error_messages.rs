//! Every core error has one way to its text, `message()`: its English rendering is the
//! `Display` text written independently in the `#[error]` attribute, its German rendering is
//! complete (no unfilled `{argument}`, no raw key) and uses the course's German terms.

use cg_core::Explain;
use cg_core::Lang;
use cg_core::Message;

fn check(display: &str, message: &Message, german: &[&str]) {
    let en = message.render(Lang::En);
    let de = message.render(Lang::De);
    assert_eq!(en, display, "English of {}", message.key);
    assert!(!de.contains('{') && !de.contains('\n'), "{de}");
    assert!(!de.contains(&message.key), "raw key in {de}");
    for w in german {
        assert!(de.contains(w), "'{w}' missing in {de}");
    }
}

#[test]
fn bresenham_wtv_scanline() {
    use cg_core::bresenham::BresenhamError as B;
    use cg_core::rational::RationalError;
    use cg_core::scanline::ScanlineError as S;
    use cg_core::wtv::WtvError as W;
    let e = B::OutOfRange(9_999_999);
    check(
        &e.to_string(),
        &e.message(),
        &["Koordinate 9999999", "Bereichs ±1000000"],
    );
    let e = B::TooLong(200_000);
    check(&e.to_string(), &e.message(), &["Linie hat 200000 Pixel"]);
    let e = W::Degenerate {
        what: "viewport",
        axis: "y",
        min: "2".into(),
        max: "1".into(),
    };
    check(
        &e.to_string(),
        &e.message(),
        &["Viewport: y_max (1) muss größer als y_min (2) sein"],
    );
    let e = W::Degenerate {
        what: "window",
        axis: "x",
        min: "2".into(),
        max: "1".into(),
    };
    check(&e.to_string(), &e.message(), &["Fenster: x_max"]);
    for (e, w) in [
        (
            W::Arithmetic(RationalError::ExponentOutOfRange("1e9999".into())),
            "der Exponent von '1e9999'",
        ),
        (
            W::Arithmetic(RationalError::DivisionByZero),
            "Division durch null",
        ),
        (
            W::Arithmetic(RationalError::Parse("x".into())),
            "'x' ist keine Zahl",
        ),
        (W::TooManyPoints, "höchstens 1000 Punkte"),
    ] {
        check(&e.to_string(), &e.message(), &[w]);
    }
    for (e, w) in [
        (S::TooFewVertices(2), "mindestens 3 Eckpunkte"),
        (S::TooManyVertices(5000), "Eckpunkte sind erlaubt"),
        (
            S::OutOfRange {
                vertex: 2,
                value: "1e9".into(),
            },
            "Eckpunkt 2: die Koordinate 1e9",
        ),
        (
            S::NotInteger {
                vertex: 1,
                text: "0.5".into(),
            },
            "keine ganze Zahl",
        ),
        (
            S::Malformed {
                vertex: 3,
                text: "1;".into(),
            },
            "hat nicht die Form X,Y",
        ),
        (
            S::ColourCount {
                expected: 3,
                got: 2,
            },
            "2 Farben angegeben für 3 Eckpunkte",
        ),
        (
            S::BadColour {
                vertex: 1,
                text: "2,0,0".into(),
            },
            "Farbe 1",
        ),
        (S::TooManyRows(20_000), "20000 Scanlines"),
        (S::TooManyEntries(300_000), "AET"),
        (
            S::BufferSize {
                width: 2,
                height: 2,
                needed: 4,
                got: 3,
            },
            "Pixelpuffer fasst 3 Pixel",
        ),
    ] {
        check(&e.to_string(), &e.message(), &[w]);
    }
}

#[test]
fn phong() {
    use cg_core::phong::PhongError as P;
    let what = |w: &str| w.to_string();
    for (e, w) in [
        (P::ZeroNormal, "Normale n ist der Nullvektor"),
        (
            P::LightAtPoint { light: 2 },
            "Lichtquelle 2 liegt im Punkt P",
        ),
        (P::ZeroLightDirection { light: 1 }, "Lichtquelle 1"),
        (P::ZeroSpotDirection { light: 1 }, "Spotrichtung"),
        (P::ViewerAtPoint, "Beobachterpunkt V"),
        (P::NegativeShininess(-2.5), "Reflexionsexponent n = -2.5"),
        (
            P::NegativeSpotExponent {
                light: 1,
                value: -1.0,
            },
            "Spot-Exponent -1",
        ),
        (
            P::SpotCutoff {
                light: 1,
                value: 95.0,
            },
            "Grenzwinkel 95°",
        ),
        (
            P::NotFinite {
                what: what("spot direction of light 3"),
            },
            "die Spotrichtung von Lichtquelle 3 ist keine endliche Zahl",
        ),
        (
            P::NotFinite { what: what("k_a") },
            "k_a ist keine endliche Zahl",
        ),
        (
            P::TooLarge {
                what: what("n (shininess)"),
                value: 1e300,
            },
            "n (Reflexionsexponent) = ",
        ),
        (
            P::NegativeTerm {
                what: what("L_s of light 2"),
                value: -1.0,
            },
            "L_s von Lichtquelle 2 = -1 ist negativ",
        ),
        (P::NoLight, "keine Lichtquelle"),
        (P::TooManyLights(17), "17 Lichtquellen"),
    ] {
        check(&e.to_string(), &e.message(), &[w]);
    }
}

#[test]
fn render_mesh_scene_trace() {
    use cg_core::render::scene::SceneError as Sc;
    use cg_core::render::transform::TransformError as T;
    use cg_core::render::{Mesh, MeshError as M, RenderError as R};
    for (e, w) in [
        (
            T::NotFinite("the eye"),
            "der Beobachterpunkt muss eine endliche Zahl sein",
        ),
        (T::ZeroAxis, "Drehachse"),
        (T::Singular, "singulär"),
        (T::EyeIsTarget, "Beobachterpunkt und Zielpunkt"),
        (T::UpParallel, "Blickrichtung"),
        (T::AxesNotOrthonormal, "orthonormal"),
        (T::NearNotPositive(-1.0), "near muss größer als 0 sein"),
        (
            T::NearNotBeforeFar {
                near: 2.0,
                far: 1.0,
            },
            "near (2) muss kleiner als far (1)",
        ),
        (
            T::EmptyVolume("aspect ratio"),
            "das Seitenverhältnis des Sichtbereichs",
        ),
        (T::BadFov(180.0), "Öffnungswinkel"),
    ] {
        check(&e.to_string(), &e.message(), &[w]);
        let r = R::Camera(e);
        check(&r.to_string(), &r.message(), &["Kamera: ", w]);
    }
    for (e, w) in [
        (
            R::EmptyViewport {
                width: 0,
                height: 3,
            },
            "Viewport darf nicht leer",
        ),
        (
            R::ViewportTooLarge {
                width: 20000,
                height: 3,
            },
            "16384×16384",
        ),
        (
            R::NoSuchMesh {
                item: 1,
                mesh: 4,
                count: 2,
            },
            "Zeichenobjekt 1 nennt Netz 4",
        ),
        (
            R::BadModelMatrix {
                item: 0,
                reason: "has a NaN or infinite entry",
            },
            "Modellmatrix",
        ),
        (
            R::BadModelMatrix {
                item: 0,
                reason: "is singular, so normals cannot be transformed",
            },
            "singulär",
        ),
        (R::TooLarge, "Szene ist zu groß"),
        (R::BadLight(2), "Lichtquelle 2"),
        (R::OutOfMemory { bytes: 12 }, "12 Bytes"),
        (
            R::PixelOutside {
                x: 5,
                y: 6,
                width: 4,
                height: 4,
            },
            "Pixel (5, 6)",
        ),
    ] {
        check(&e.to_string(), &e.message(), &[w]);
    }
    for (e, w) in [
        (Sc::NoSuchNode(3), "Knoten 3"),
        (
            Sc::NoSuchMesh {
                node: "a".into(),
                mesh: 2,
            },
            "Netz 2",
        ),
        (Sc::Cycle("a".into()), "Zyklus"),
        (Sc::TooLarge, "Graph ist zu groß"),
        (Sc::NotFinite("a".into()), "Matrix"),
        (Sc::UnknownPreset("x".into()), "unbekannte Szene 'x'"),
    ] {
        check(&e.to_string(), &e.message(), &[w]);
    }
    for (e, w) in [
        (
            M::IndexOutOfRange {
                face: 1,
                index: 9,
                count: 3,
            },
            "Fläche 1 nennt Ecke 9",
        ),
        (M::NotFinite(2), "Ecke 2"),
        (M::Empty, "keine Dreiecke"),
        (M::TooLarge, "Netz ist zu groß"),
    ] {
        check(&e.to_string(), &e.message(), &[w]);
    }
    let e = Mesh::from_off("OFF\n1 0 0\n0 x 0\n").expect_err("not a number");
    check(
        &e.to_string(),
        &e.message(),
        &["OFF: Zeile 3: 'x' ist keine Zahl"],
    );
    let e = Mesh::uv_sphere(1, 1).expect_err("too few segments");
    check(&e.to_string(), &e.message(), &["UV-Kugel"]);
    let e = cg_core::Trace::from_json("{").expect_err("not JSON");
    check(&e.to_string(), &e.message(), &["keine Trace-Datei"]);
}
