//! Cell-list neighbour search against brute force.
use castfmu_core::numerics::neighbours::{CellList, NeighbourError};

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn brute(points: &[[f64; 2]], x: [f64; 2], r: f64) -> Vec<usize> {
    (0..points.len())
        .filter(|&i| {
            let (dx, dy) = (points[i][0] - x[0], points[i][1] - x[1]);
            dx * dx + dy * dy <= r * r
        })
        .collect()
}

#[test]
fn cell_list_equals_brute_force_on_random_points() {
    let mut rng = Rng(0xDEAD_BEEF_1234_5678);
    let mut out = Vec::new();
    let mut total = 0usize;
    for trial in 0..20 {
        let n = 50 + 100 * trial;
        let scale = 1e-3 * (1.0 + trial as f64); // SI metres, several box sizes
        let pts: Vec<[f64; 2]> = (0..n)
            .map(|_| [scale * rng.next(), 0.5 * scale * rng.next()])
            .collect();
        // Cell size smaller than, equal to and larger than the query radius.
        let r = scale * (0.02 + 0.2 * rng.next());
        let cell = r * [0.5, 1.0, 2.3][trial % 3];
        let mut list = CellList::new(&pts, cell).expect("cells");
        for q in 0..200 {
            // Queries inside and outside the bounding box.
            let x = [
                scale * (1.4 * rng.next() - 0.2),
                scale * (0.8 * rng.next() - 0.15),
            ];
            list.within(x, r, &mut out);
            out.sort_unstable();
            assert_eq!(out, brute(&pts, x, r), "trial {trial} query {q}");
            total += out.len();
        }
        // Querying at the points themselves (exactly on bins' edges too).
        for i in (0..n).step_by(7) {
            list.within(pts[i], r, &mut out);
            out.sort_unstable();
            assert_eq!(out, brute(&pts, pts[i], r));
        }
        // Rebuild after a move reuses the buffers and stays exact.
        let moved: Vec<[f64; 2]> = pts
            .iter()
            .map(|p| [p[0] + 0.1 * scale, p[1] - 0.3 * scale])
            .collect();
        list.rebuild(&moved, cell).unwrap();
        list.within(moved[0], r, &mut out);
        out.sort_unstable();
        assert_eq!(out, brute(&moved, moved[0], r));
    }
    assert!(total > 10_000, "the test must find neighbours: {total}");
}

#[test]
fn bad_input_is_a_typed_error() {
    assert_eq!(
        CellList::new(&[[0.0, 0.0]], 0.0).unwrap_err(),
        NeighbourError::CellSize(0.0)
    );
    assert!(matches!(
        CellList::new(&[[0.0, f64::NAN]], 1.0).unwrap_err(),
        NeighbourError::NonFinite { index: 0, .. }
    ));
    assert!(matches!(
        CellList::new(&[[0.0, 0.0], [1e9, 1e9]], 1e-3).unwrap_err(),
        NeighbourError::TooManyCells { .. }
    ));
    let empty = CellList::new(&[], 1.0).unwrap();
    let mut out = vec![3];
    empty.within([0.0, 0.0], 1.0, &mut out);
    assert!(out.is_empty());
}
