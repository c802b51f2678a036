//! The terrain's relief (pass 1 b, after the ground plane): the height map's raised cells as
//! Lambert-shaded triangles, split as the physics splits them, within [`size::TERRAIN_RADIUS`]
//! of the look-at point at [`size::TERRAIN_STEP`] resolution, drawn back to front (painter's
//! order; the relief is a height field seen from above, so far-before-near is exact for it).
//! Cells at height 0 everywhere are the ground plane, already drawn.

use super::canvas::{scaled, Canvas};
use super::style::{palette, size};
use super::V3;
use crate::terrain::HeightMap;

/// Draws `map` around `target`.
pub(super) fn draw_terrain(canvas: &mut Canvas, map: &HeightMap, target: &V3) {
    let (nx, ny) = map.size();
    let step = ((size::TERRAIN_STEP / map.cell()).round() as usize).max(1);
    let [x0, y0, _] = map.vertex(0, 0);
    let r = size::TERRAIN_RADIUS;
    let index = |v: f64, o: f64, n: usize| -> usize {
        (((v - o) / map.cell()).floor().max(0.0) as usize).min(n - 1)
    };
    let (j0, j1) = (index(target.x - r, x0, nx), index(target.x + r, x0, nx));
    let (i0, i1) = (index(target.y - r, y0, ny), index(target.y + r, y0, ny));
    let light = V3::from(size::LIGHT).normalize();
    let eye = canvas.cam.eye;
    let mut triangles: Vec<(f64, [V3; 3], [u8; 4])> = Vec::new();
    let vertex = |i: usize, j: usize| V3::from(map.vertex(i.min(ny - 1), j.min(nx - 1)));
    let mut i = i0 - i0 % step;
    while i < i1 {
        let mut j = j0 - j0 % step;
        while j < j1 {
            let (p00, p01) = (vertex(i, j), vertex(i, j + step));
            let (p10, p11) = (vertex(i + step, j), vertex(i + step, j + step));
            if [p00, p01, p10, p11].iter().any(|p| p.z != 0.0) {
                // (x, y) → (x + 1, y) is p01, (x, y + 1) is p10: split along p01–p10.
                for tri in [[p00, p01, p10], [p11, p10, p01]] {
                    let n = (tri[1] - tri[0]).cross(&(tri[2] - tri[0]));
                    let centre = (tri[0] + tri[1] + tri[2]) / 3.0;
                    let Some(n) = n.try_normalize(1e-12) else {
                        continue;
                    };
                    let n = if n.z < 0.0 { -n } else { n };
                    if n.dot(&(eye - centre)) <= 0.0 {
                        continue; // facing away from the camera
                    }
                    let shade = size::AMBIENT + size::DIFFUSE * n.dot(&light).max(0.0);
                    let depth = canvas.cam.to_camera(&centre).z;
                    triangles.push((depth, tri, scaled(palette::TERRAIN, shade)));
                }
            }
            j += step;
        }
        i += step;
    }
    triangles.sort_by(|a, b| b.0.total_cmp(&a.0));
    for (_, tri, colour) in triangles {
        canvas.fill_polygon_solid(tri, colour);
    }
}
