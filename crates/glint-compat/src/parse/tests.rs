use super::*;
use crate::diag::FileId;
use crate::pp::preprocess;
use crate::version::Stage;

fn items(src: &str) -> (Vec<Token>, Vec<Item>, Vec<Diagnostic>) {
    let mut d = Vec::new();
    let p = preprocess(FileId(0), src, Stage::Vertex, &[], &mut d);
    let items = parse(
        &p.tokens,
        Span::new(FileId(0), src.len(), src.len()),
        &mut d,
    );
    (p.tokens, items, d)
}

#[test]
fn the_lecture_uniforms() {
    let (t, items, d) = items(
        "uniform vec4 AmbientProduct, DiffuseProduct, SpecularProduct;\nuniform mat4 ModelView;\nvoid main() { }",
    );
    assert!(d.is_empty(), "{d:?}");
    let Item::Var(v) = &items[0] else {
        panic!("{:?}", items[0])
    };
    assert_eq!(v.quals.storage(), Some(Storage::Uniform));
    assert_eq!(&*v.ty.name, "vec4");
    let names: Vec<_> = v.decls.iter().map(|d| &*d.name).collect();
    assert_eq!(
        names,
        ["AmbientProduct", "DiffuseProduct", "SpecularProduct"]
    );
    let Item::Function(f) = &items[2] else {
        panic!()
    };
    assert_eq!(&*f.name, "main");
    assert!(t[f.body.clone().expect("definition").start].is("{"));
}

#[test]
fn blocks_structs_and_layouts() {
    let (t, items, d) = items(
        "struct L { vec3 p; float w[2]; };\nlayout(std140, binding = 2) uniform M { mat4 a; } m;\nuniform L l[2];\nfloat f(in sampler2D s, vec2 uv);",
    );
    assert!(d.is_empty(), "{d:?}");
    assert!(matches!(&items[0], Item::Struct(s) if s.members.len() == 2));
    let Item::Block(b) = &items[1] else { panic!() };
    assert_eq!(&*b.name, "M");
    assert_eq!(b.instance.as_ref().map(|i| &*i.name), Some("m"));
    let v = b.quals.layout_value("binding").expect("binding");
    assert!(t[v.start].is("2"));
    let Item::Function(f) = &items[3] else {
        panic!()
    };
    assert!(f.body.is_none());
    assert_eq!(&*f.params[0].ty.name, "sampler2D");
}

#[test]
fn a_bad_declaration_is_skipped_and_the_rest_parsed() {
    let (_, items, d) = items("uniform vec4 ;\nuniform float s;\n");
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].message, "declaration declares nothing");
    assert_eq!(items.len(), 1);
}

/// Found by fuzzing: a qualifier list without its `;` ran the parser past the end forever.
#[test]
fn qualifier_only_declaration_without_semicolon_ends() {
    let (_, _, d) = items("precise a, b");
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].message, "expected ';' at the end of the file");
}

#[test]
fn deep_nesting_is_rejected() {
    let src = format!("float x = {}1{};", "(".repeat(5000), ")".repeat(5000));
    let (_, _, d) = items(&src);
    assert_eq!(d[0].message, "brackets nested more than 512 deep");
}
