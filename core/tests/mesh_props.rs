//! The mesh readers on untrusted files: random text and mutations of valid OBJ, MTL and OFF
//! files never panic, and what they build is bounded by the size of the file.

use cg_core::Explain;
use cg_core::render::{Mesh, MeshError};
use proptest::prelude::*;

const OFF: &str = "OFF\n# a square and a triangle\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 2 1\n4 0 1 2 3 255 0 0\n3 3 2 4\n";
const OBJ: &str = "mtllib m.mtl\no a\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nusemtl red\nf 1/1/1 2/1/1 3/1/1 4/1/1\no b\nv 0 0 1\nv 1 0 1\nv 0 1 1\nusemtl blue\nf -3 -2 -1\n";
const MTL: &str =
    "newmtl red\nKa 0.1 0 0\nKd 1 0 0\nKs 1 1 1\nNs 10\nnewmtl blue\nKd 0 0 1\nd 0.5\n";

/// Whatever a reader builds is bounded by the text: every vertex and every triangle needs
/// bytes of its own (a triangle of a fan at least one index, "0 ").
fn assert_bounded(mesh: &Mesh, bytes: usize) {
    assert!(
        mesh.positions.len() <= bytes,
        "{} vertices",
        mesh.positions.len()
    );
    assert!(
        mesh.triangles.len() <= bytes,
        "{} triangles",
        mesh.triangles.len()
    );
    assert_eq!(mesh.normals.len(), mesh.positions.len());
    assert_eq!(mesh.face_material.len(), mesh.triangles.len());
    for t in &mesh.triangles {
        assert!(t.iter().all(|&i| (i as usize) < mesh.positions.len()));
    }
    assert!(mesh.positions.iter().all(|p| p.is_finite()));
}

fn off(text: &str) {
    match Mesh::from_off(text) {
        Ok(m) => assert_bounded(&m, text.len()),
        Err(e) => {
            // Every error is one line in both languages.
            for lang in [cg_core::Lang::En, cg_core::Lang::De] {
                let line = e.message().render(lang);
                assert!(!line.is_empty() && !line.contains('\n') && !line.contains("render."));
            }
        }
    }
}

fn obj(bytes: &[u8], mtl: &[u8]) {
    let r = Mesh::from_obj(bytes, &mut |_| Some(mtl.to_vec()));
    if let Ok(m) = r {
        assert_bounded(&m, bytes.len());
        assert!(!m.materials.is_empty());
    }
}

#[derive(Debug, Clone)]
enum Mutation {
    Truncate(f64),
    Byte(f64, u8),
    Insert(f64, String),
    Remove(f64, f64),
    Duplicate(f64, f64),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (0.0..1.0f64).prop_map(Mutation::Truncate),
        (0.0..1.0f64, any::<u8>()).prop_map(|(f, b)| Mutation::Byte(f, b)),
        (
            0.0..1.0f64,
            prop_oneof![
                Just("18446744073709551615".to_string()),
                Just("-9223372036854775808".to_string()),
                Just("4294967295".to_string()),
                Just("1e39".to_string()),
                Just("nan".to_string()),
                Just("-0".to_string()),
                Just("\n".to_string()),
                Just("#".to_string()),
                Just("/".to_string()),
                Just(" ".to_string()),
                "[-0-9 /\\n.e]{0,12}",
                "(f|v|vn|vt|o|g|usemtl|mtllib|s) [-0-9 /]{0,12}\\n",
            ]
        )
            .prop_map(|(f, s)| Mutation::Insert(f, s)),
        (0.0..1.0f64, 0.0..0.2f64).prop_map(|(f, l)| Mutation::Remove(f, l)),
        (0.0..1.0f64, 0.0..0.3f64).prop_map(|(f, l)| Mutation::Duplicate(f, l)),
    ]
}

fn apply(base: &[u8], mutations: &[Mutation]) -> Vec<u8> {
    let mut b = base.to_vec();
    for m in mutations {
        let at = |f: f64, len: usize| ((len as f64 * f) as usize).min(len);
        match m {
            Mutation::Truncate(f) => b.truncate(at(*f, b.len())),
            Mutation::Byte(f, v) => {
                let i = at(*f, b.len());
                if let Some(x) = b.get_mut(i) {
                    *x = *v;
                }
            }
            Mutation::Insert(f, s) => {
                let i = at(*f, b.len());
                b.splice(i..i, s.bytes());
            }
            Mutation::Remove(f, l) => {
                let i = at(*f, b.len());
                let j = (i + (b.len() as f64 * l) as usize).min(b.len());
                b.drain(i..j);
            }
            Mutation::Duplicate(f, l) => {
                let i = at(*f, b.len());
                let j = (i + (b.len() as f64 * l) as usize).min(b.len());
                let copy = b[i..j].to_vec();
                b.splice(j..j, copy);
            }
        }
    }
    b
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]

    #[test]
    fn off_random_text_never_panics(s in "(OFF\n)?[-0-9 .e#\n]{0,200}") {
        off(&s);
    }

    #[test]
    fn off_any_string_never_panics(s in any::<String>()) {
        off(&s);
    }

    #[test]
    fn off_mutations_never_panic(ms in prop::collection::vec(mutation(), 1..5)) {
        let b = apply(OFF.as_bytes(), &ms);
        off(&String::from_utf8_lossy(&b));
    }

    #[test]
    fn obj_random_bytes_never_panic(b in prop::collection::vec(any::<u8>(), 0..300)) {
        obj(&b, MTL.as_bytes());
    }

    #[test]
    fn obj_random_lines_never_panic(s in "((v|vn|vt|f|o|usemtl|mtllib) [-0-9 ./e]{0,20}\n){0,12}") {
        obj(s.as_bytes(), MTL.as_bytes());
    }

    #[test]
    fn obj_and_mtl_mutations_never_panic(
        ms in prop::collection::vec(mutation(), 1..5),
        mtl_ms in prop::collection::vec(mutation(), 0..3),
    ) {
        let o = apply(OBJ.as_bytes(), &ms);
        let m = apply(MTL.as_bytes(), &mtl_ms);
        obj(&o, &m);
    }
}

#[test]
fn the_unmutated_files_load() {
    let m = Mesh::from_off(OFF).unwrap_or_default();
    assert_eq!(m.triangles.len(), 3);
    let m =
        Mesh::from_obj(OBJ.as_bytes(), &mut |_| Some(MTL.as_bytes().to_vec())).unwrap_or_default();
    assert_eq!(m.triangles.len(), 3);
    assert_eq!(m.positions.len(), 7);
    assert_eq!(m.materials.len(), 2);
}

#[test]
fn counts_are_checked_before_they_are_used() {
    let max = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n18446744073709551615 0 1 2\n";
    match Mesh::from_off(max) {
        Err(e @ MeshError::Parse { .. }) => {
            assert_eq!(
                e.message().render(cg_core::Lang::En),
                "OFF: line 6: the face says 18446744073709551615 vertices, but its line has 3 indices"
            );
            assert_eq!(
                e.message().render(cg_core::Lang::De),
                "OFF: Zeile 6: die Fläche nennt 18446744073709551615 Ecken, ihre Zeile hat aber 3 Indizes"
            );
        }
        other => panic!("{other:?}"),
    }
    let promise = "OFF\n1000000 1000000 0\n0 0 0\n";
    assert_eq!(
        Mesh::from_off(promise).map_err(|e| e.to_string()),
        Err(
            "OFF: line 2: the header promises 1000000 vertices and 1000000 faces, more than the 1 lines after it"
                .to_string()
        )
    );
    assert_eq!(
        Mesh::from_off("OFF\n18446744073709551615 1 0\n"),
        Err(MeshError::TooLarge)
    );
    // Faces with fewer than three vertices add nothing.
    let thin = "OFF\n3 3 0\n0 0 0\n1 0 0\n0 1 0\n0\n2 0 1\n3 0 1 2\n";
    assert_eq!(
        Mesh::from_off(thin).map(|m| m.triangles),
        Ok(vec![[0, 1, 2]])
    );
    // A fan larger than the triangle limit is refused as it is read.
    let obj_index = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 18446744073709551615\n";
    assert!(matches!(
        Mesh::from_obj(obj_index, &mut |_| None),
        Err(MeshError::Parse { .. } | MeshError::IndexOutOfRange { .. })
    ));
}
