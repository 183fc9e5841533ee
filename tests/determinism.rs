//! Output is byte-identical however it is produced: every corpus program compiled twice, in
//! opposite orders, and on one thread against two at once.

mod common;

use common::{compile, corpus, CorpusProgram};

/// Everything a compile writes, per program.
fn outputs(p: &CorpusProgram) -> Vec<Vec<u8>> {
    let (_, r) = compile(&[&p.vert, &p.frag]);
    let c = r.unwrap_or_else(|_| panic!("{} compiles", p.name));
    c.stages
        .iter()
        .flat_map(|s| {
            [
                s.spirv_bytes(),
                s.wgsl
                    .clone()
                    .expect("the default targets hold WGSL")
                    .into_bytes(),
                s.lowered.source.clone().into_bytes(),
            ]
        })
        .collect()
}

#[test]
fn outputs_do_not_depend_on_order_or_threads() {
    let programs = corpus();
    let forward: Vec<Vec<Vec<u8>>> = programs.iter().map(outputs).collect();
    let mut backward: Vec<Vec<Vec<u8>>> = programs.iter().rev().map(outputs).collect();
    backward.reverse();
    assert!(forward == backward, "outputs differ between orders");
    let (even, odd): (Vec<_>, Vec<_>) = std::thread::scope(|s| {
        let a = s.spawn(|| programs.iter().step_by(2).map(outputs).collect::<Vec<_>>());
        let b = s.spawn(|| {
            programs
                .iter()
                .skip(1)
                .step_by(2)
                .map(outputs)
                .collect::<Vec<_>>()
        });
        (a.join().expect("thread"), b.join().expect("thread"))
    });
    for (i, o) in forward.iter().enumerate() {
        let threaded = if i % 2 == 0 {
            &even[i / 2]
        } else {
            &odd[i / 2]
        };
        assert!(
            o == threaded,
            "{}: outputs differ on two threads",
            programs[i].name
        );
    }
}
