//! A terrain as a regular grid of heights over the ground plane, z up. The simulation collides
//! with it as a parry triangle mesh (`sim::ground`) that splits each cell into two triangles
//! along its (x₁, y₀)–(x₀, y₁) diagonal; [`HeightMap::height_at`] interpolates on those same
//! triangles, so what perception reads is exactly the surface the feet touch
//! (`tests/terrain.rs` checks it against parry's ray casts).

use crate::error::Error;

/// Heights `z[i][j]` at `x = x0 + j·cell`, `y = y0 + i·cell`, m.
#[derive(Clone, Debug, PartialEq)]
pub struct HeightMap {
    x0: f64,
    y0: f64,
    cell: f64,
    nx: usize,
    ny: usize,
    heights: Vec<f64>,
}

impl HeightMap {
    /// A flat map of `nx × ny` vertices (at least 2 × 2) spaced `cell` m from `(x0, y0)`.
    pub fn flat(x0: f64, y0: f64, cell: f64, nx: usize, ny: usize) -> Result<HeightMap, Error> {
        if !(cell.is_finite() && cell > 0.0) {
            return Err(Error::invalid(
                "cell",
                format!("must be finite and > 0, got {cell}"),
            ));
        }
        if nx < 2 || ny < 2 {
            return Err(Error::invalid(
                "size",
                "a height map needs at least 2 × 2 vertices",
            ));
        }
        if !(x0.is_finite() && y0.is_finite()) {
            return Err(Error::invalid("origin", "must be finite"));
        }
        Ok(HeightMap {
            x0,
            y0,
            cell,
            nx,
            ny,
            heights: vec![0.0; nx * ny],
        })
    }

    /// Vertices along x and y.
    pub fn size(&self) -> (usize, usize) {
        (self.nx, self.ny)
    }

    /// Vertex spacing, m.
    pub fn cell(&self) -> f64 {
        self.cell
    }

    /// The world position of vertex (i, j): row i along y, column j along x.
    pub fn vertex(&self, i: usize, j: usize) -> [f64; 3] {
        [
            self.x0 + j as f64 * self.cell,
            self.y0 + i as f64 * self.cell,
            self.heights[i * self.nx + j],
        ]
    }

    /// The x and y extents, m: ((x_min, x_max), (y_min, y_max)).
    pub fn extent(&self) -> ((f64, f64), (f64, f64)) {
        (
            (self.x0, self.x0 + (self.nx - 1) as f64 * self.cell),
            (self.y0, self.y0 + (self.ny - 1) as f64 * self.cell),
        )
    }

    /// Sets every vertex's height to `f(x, y)`; fails, changing nothing, if any is not finite
    /// or negative (a board stands on the ground at z = 0, which goes on around it).
    pub fn set_with(&mut self, f: impl Fn(f64, f64) -> f64) -> Result<(), Error> {
        let mut heights = Vec::with_capacity(self.heights.len());
        for i in 0..self.ny {
            for j in 0..self.nx {
                let [x, y, _] = self.vertex(i, j);
                let z = f(x, y);
                if !(z.is_finite() && z >= 0.0) {
                    return Err(Error::invalid(
                        "height",
                        format!("must be finite and >= 0, got {z} at ({x}, {y})"),
                    ));
                }
                heights.push(z);
            }
        }
        self.heights = heights;
        Ok(())
    }

    /// The height of vertex (i, j), m.
    pub fn height(&self, i: usize, j: usize) -> f64 {
        self.heights[i * self.nx + j]
    }

    /// Raises every vertex in the rectangle [x_min, x_max] × [y_min, y_max] to at least
    /// `height` (a block standing on the map); fails, changing nothing, on a negative or
    /// non-finite height or bounds.
    pub fn raise_block(&mut self, x: (f64, f64), y: (f64, f64), height: f64) -> Result<(), Error> {
        if !(height.is_finite() && height >= 0.0) {
            return Err(Error::invalid(
                "height",
                format!("must be finite and >= 0, got {height}"),
            ));
        }
        if ![x.0, x.1, y.0, y.1].iter().all(|v| v.is_finite()) {
            return Err(Error::invalid("block", "bounds must be finite"));
        }
        let cols = self.index_range(x, self.x0, self.nx);
        let rows = self.index_range(y, self.y0, self.ny);
        for i in rows {
            for j in cols.clone() {
                let z = &mut self.heights[i * self.nx + j];
                *z = z.max(height);
            }
        }
        Ok(())
    }

    /// The vertex indices whose coordinate (origin `o`, `n` vertices) lies in [lo, hi].
    fn index_range(&self, (lo, hi): (f64, f64), o: f64, n: usize) -> std::ops::Range<usize> {
        let first = ((lo - o) / self.cell).ceil().max(0.0) as usize;
        let last = (((hi - o) / self.cell).floor() + 1.0).clamp(0.0, n as f64) as usize;
        first.min(last)..last
    }

    /// The highest vertex, m.
    pub fn max_height(&self) -> f64 {
        self.heights
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// The surface's height at (x, y), on the mesh's triangles; outside the map, the height of
    /// the nearest point on its border.
    pub fn height_at(&self, x: f64, y: f64) -> f64 {
        let u = ((x - self.x0) / self.cell).clamp(0.0, (self.nx - 1) as f64);
        let v = ((y - self.y0) / self.cell).clamp(0.0, (self.ny - 1) as f64);
        let j = (u.floor() as usize).min(self.nx - 2);
        let i = (v.floor() as usize).min(self.ny - 2);
        let (fu, fv) = (u - j as f64, v - i as f64);
        let z = |di: usize, dj: usize| self.heights[(i + di) * self.nx + j + dj];
        // parry's split, along (1, 0)–(0, 1) in (u, v): below it (fu + fv ≤ 1) the triangle
        // (0,0), (1,0), (0,1); above it (1,1), (1,0), (0,1).
        if fu + fv <= 1.0 {
            z(0, 0) + fu * (z(0, 1) - z(0, 0)) + fv * (z(1, 0) - z(0, 0))
        } else {
            z(1, 1) + (1.0 - fu) * (z(1, 0) - z(1, 1)) + (1.0 - fv) * (z(0, 1) - z(1, 1))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plane_is_interpolated_exactly_and_the_border_extends() {
        let mut m = HeightMap::flat(-0.5, -0.3, 0.05, 21, 13).unwrap();
        m.set_with(|x, y| 0.1 * x - 0.2 * y + 0.2).unwrap();
        for (x, y) in [(0.0, 0.0), (0.123, -0.077), (0.47, 0.29), (-0.5, -0.3)] {
            assert!((m.height_at(x, y) - (0.1 * x - 0.2 * y + 0.2)).abs() < 1e-12);
        }
        // Outside: the nearest border point's height.
        assert!((m.height_at(5.0, 0.0) - m.height_at(0.5, 0.0)).abs() < 1e-12);
        let ((x0, x1), (y0, y1)) = m.extent();
        for (a, b) in [(x0, -0.5), (x1, 0.5), (y0, -0.3), (y1, 0.3)] {
            assert!((a - b).abs() < 1e-12);
        }
    }

    #[test]
    fn bad_sizes_and_heights_are_refused() {
        assert!(HeightMap::flat(0.0, 0.0, 0.0, 4, 4).is_err());
        assert!(HeightMap::flat(0.0, 0.0, 0.1, 1, 4).is_err());
        let mut m = HeightMap::flat(0.0, 0.0, 0.1, 4, 4).unwrap();
        let before = m.clone();
        assert!(m
            .set_with(|x, _| if x > 0.15 { f64::NAN } else { 0.0 })
            .is_err());
        assert!(m.set_with(|x, _| x - 0.1).is_err(), "negative heights");
        assert!(m.raise_block((0.0, 0.2), (0.0, 0.2), -0.01).is_err());
        assert!(m.raise_block((0.0, f64::NAN), (0.0, 0.2), 0.01).is_err());
        assert_eq!(m, before);
    }
}
