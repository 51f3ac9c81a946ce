//! Clipping of points, lines and polygons against the view volume and the user clip planes
//! (OpenGL 1.5 section 2.12).
//!
//! In: vertices in clip space, `stride` floats each: x, y, z, w first, then the varyings the draw
//! carries (colours of both faces, texture coordinates, fog coordinate, the user-plane distances).
//! Out: clipped primitives as lists of vertex indices into the same [`ClipVerts`], whose new vertices
//! are appended at the end. Every float of a new vertex is interpolated linearly in clip space, which
//! is what the spec asks of every attribute (section 2.12: "the value of each attribute is
//! interpolated").
//! Invariants: a vertex is inside a plane when its distance is ≥ 0; the view-volume planes are
//! −w ≤ x, y, z ≤ w, so vertices with w ≤ 0 are never inside all of them and primitives that cross
//! w = 0 come out with w > 0 on every vertex.

/// Vertices as flat rows of `stride` floats.
#[derive(Clone, Debug, Default)]
pub struct ClipVerts {
    pub stride: usize,
    pub data: Vec<f32>,
}

impl ClipVerts {
    pub fn new(stride: usize) -> Self {
        ClipVerts { stride, data: Vec::new() }
    }
    pub fn len(&self) -> usize {
        if self.stride == 0 {
            0
        } else {
            self.data.len() / self.stride
        }
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    #[inline]
    pub fn vertex(&self, i: usize) -> &[f32] {
        &self.data[i * self.stride..(i + 1) * self.stride]
    }
    #[inline]
    pub fn vertex_mut(&mut self, i: usize) -> &mut [f32] {
        let s = self.stride;
        &mut self.data[i * s..(i + 1) * s]
    }
    /// Appends the vertex a + (b − a)·t and returns its index.
    pub fn push_lerp(&mut self, a: usize, b: usize, t: f32) -> usize {
        let s = self.stride;
        let idx = self.len();
        self.data.reserve(s);
        for k in 0..s {
            let va = self.data[a * s + k];
            let vb = self.data[b * s + k];
            self.data.push(va + (vb - va) * t);
        }
        idx
    }
}

/// The clip planes that apply to a draw: the six of the view volume and the enabled user planes,
/// whose distances the vertex stage stored at `user_offset..user_offset + user_count` of each vertex.
#[derive(Clone, Copy, Debug)]
pub struct ClipPlanes {
    pub user_offset: usize,
    pub user_count: usize,
}

impl ClipPlanes {
    fn count(&self) -> usize {
        6 + self.user_count
    }
    /// Signed distance of vertex `v` from plane `p`: ≥ 0 inside.
    #[inline]
    fn distance(&self, v: &[f32], p: usize) -> f32 {
        let (x, y, z, w) = (v[0], v[1], v[2], v[3]);
        match p {
            0 => w + x,
            1 => w - x,
            2 => w + y,
            3 => w - y,
            4 => w + z,
            5 => w - z,
            _ => v[self.user_offset + p - 6],
        }
    }
    /// Bit p set when the vertex is outside plane p.
    #[inline]
    pub fn outcode(&self, v: &[f32]) -> u32 {
        let mut code = 0;
        for p in 0..self.count() {
            // A NaN distance counts as outside, so NaN input never reaches the rasterizer.
            if !(self.distance(v, p) >= 0.0) {
                code |= 1 << p;
            }
        }
        code
    }
}

/// A polygon vertex for clipping: the index of its data and the edge flag of the edge that
/// starts at it (section 2.6.2). Edges that clipping creates along a clip plane are not
/// boundary edges, as in Mesa: polygon mode LINE does not outline the clip boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PolyVertex {
    pub index: usize,
    pub edge: bool,
}

/// Clips a convex polygon. `poly` holds its vertices in order; on return it holds the clipped
/// polygon (empty when nothing is left). `scratch` is working space.
///
/// A polygon with a vertex whose clip coordinates are not all finite (NaN or infinite x, y, z
/// or w) is discarded whole, in every polygon mode: the spec leaves such input undefined, and
/// Mesa's clipper drops the triangle, so polygon mode POINT or LINE draws none of its other
/// vertices or edges either (measured with llvmpipe and softpipe).
pub fn clip_polygon(verts: &mut ClipVerts, planes: &ClipPlanes, poly: &mut Vec<PolyVertex>, scratch: &mut Vec<PolyVertex>) {
    let mut all_codes = 0u32;
    let mut any_codes = 0u32;
    let mut first = true;
    for pv in poly.iter() {
        let v = verts.vertex(pv.index);
        if !v[..4].iter().all(|c| c.is_finite()) {
            poly.clear();
            return;
        }
        let c = planes.outcode(v);
        any_codes |= c;
        all_codes = if first { c } else { all_codes & c };
        first = false;
    }
    if all_codes != 0 {
        poly.clear();
        return;
    }
    if any_codes == 0 {
        return;
    }
    for p in 0..planes.count() {
        if any_codes & (1 << p) == 0 {
            continue;
        }
        scratch.clear();
        let n = poly.len();
        for i in 0..n {
            let cur = poly[i];
            let next = poly[(i + 1) % n];
            let d_cur = planes.distance(verts.vertex(cur.index), p);
            let d_next = planes.distance(verts.vertex(next.index), p);
            let cur_in = d_cur >= 0.0;
            let next_in = d_next >= 0.0;
            if cur_in {
                scratch.push(cur);
            }
            if cur_in != next_in {
                // Interpolate from the endpoint nearer the plane (the inside one on a tie), so
                // that the result does not depend on the direction the edge is walked and t is
                // at most 1/2: from a far endpoint (w = 1e30) a t that rounds to 1 would cancel
                // the coordinates to garbage (w = 0). Mesa's clipper also starts at the nearer end.
                let (inside, outside, d_in, d_out) =
                    if cur_in { (cur.index, next.index, d_cur, d_next) } else { (next.index, cur.index, d_next, d_cur) };
                let idx = if -d_out < d_in {
                    verts.push_lerp(outside, inside, d_out / (d_out - d_in))
                } else {
                    verts.push_lerp(inside, outside, d_in / (d_in - d_out))
                };
                // Leaving the volume: the new vertex starts the edge along the plane (not a
                // boundary). Entering: the new vertex starts the rest of the original edge.
                let edge = if cur_in { false } else { cur.edge };
                scratch.push(PolyVertex { index: idx, edge });
            }
        }
        core::mem::swap(poly, scratch);
        if poly.len() < 3 {
            poly.clear();
            return;
        }
    }
}

/// Clips a line segment; returns the indices of its clipped endpoints, or `None` when nothing is left.
pub fn clip_line(verts: &mut ClipVerts, planes: &ClipPlanes, a: usize, b: usize) -> Option<(usize, usize)> {
    let ca = planes.outcode(verts.vertex(a));
    let cb = planes.outcode(verts.vertex(b));
    if ca & cb != 0 {
        return None;
    }
    if ca | cb == 0 {
        return Some((a, b));
    }
    let mut t0 = 0.0f32;
    let mut t1 = 1.0f32;
    for p in 0..planes.count() {
        if (ca | cb) & (1 << p) == 0 {
            continue;
        }
        let da = planes.distance(verts.vertex(a), p);
        let db = planes.distance(verts.vertex(b), p);
        if da < 0.0 && db < 0.0 {
            return None;
        }
        let t = da / (da - db);
        if da < 0.0 {
            t0 = t0.max(t);
        } else if db < 0.0 {
            t1 = t1.min(t);
        }
        if t0 > t1 {
            return None;
        }
    }
    let na = if t0 > 0.0 { verts.push_lerp(a, b, t0) } else { a };
    let nb = if t1 < 1.0 { verts.push_lerp(a, b, t1) } else { b };
    Some((na, nb))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn verts(list: &[[f32; 5]]) -> ClipVerts {
        let mut v = ClipVerts::new(5);
        for p in list {
            v.data.extend_from_slice(p);
        }
        v
    }
    const VIEW: ClipPlanes = ClipPlanes { user_offset: 4, user_count: 0 };

    fn poly(n: usize) -> Vec<PolyVertex> {
        (0..n).map(|index| PolyVertex { index, edge: true }).collect()
    }

    #[test]
    fn inside_polygon_is_untouched_and_outside_is_dropped() {
        let mut v = verts(&[[0.0, 0.0, 0.0, 1.0, 0.0], [0.5, 0.0, 0.0, 1.0, 0.0], [0.0, 0.5, 0.0, 1.0, 0.0]]);
        let mut p = poly(3);
        let mut s = Vec::new();
        clip_polygon(&mut v, &VIEW, &mut p, &mut s);
        assert_eq!(p, poly(3));
        let mut v = verts(&[[2.0, 0.0, 0.0, 1.0, 0.0], [3.0, 0.0, 0.0, 1.0, 0.0], [2.0, 0.5, 0.0, 1.0, 0.0]]);
        let mut p = poly(3);
        clip_polygon(&mut v, &VIEW, &mut p, &mut s);
        assert!(p.is_empty());
    }

    #[test]
    fn a_polygon_with_a_non_finite_vertex_is_dropped_whole() {
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            for k in 0..4 {
                let mut c = [0.0f32, 0.5, 0.0, 1.0, 0.0];
                c[k] = bad;
                let mut v = verts(&[[-0.5, -0.5, 0.0, 1.0, 0.0], [0.5, -0.5, 0.0, 1.0, 0.0], c]);
                let mut p = poly(3);
                clip_polygon(&mut v, &VIEW, &mut p, &mut Vec::new());
                assert!(p.is_empty(), "{bad} at {k}");
            }
        }
    }

    #[test]
    fn a_far_vertex_does_not_cancel_the_new_vertex() {
        // a at w = 1e30 is inside; c pokes out of y >= -w by 0.47. The new vertex on c -> a must
        // sit next to c (w near 1), not at a + (c - a) * 1 = (0, -1, -1, 0).
        let a = [2.1e9f32, 0.0, 0.0, 1e30, 0.0];
        let b = [0.3f32, 0.0, 0.0, 1.0, 0.0];
        let c = [-0.2185f32, -1.0, -0.5, 0.529, 0.0];
        let mut v = verts(&[a, b, c]);
        let mut p = poly(3);
        clip_polygon(&mut v, &VIEW, &mut p, &mut Vec::new());
        assert_eq!(p.len(), 4);
        for pv in p.iter().filter(|pv| pv.index >= 3) {
            let n = v.vertex(pv.index);
            assert!(n[3] > 0.5 && n[3] < 1.5, "{n:?}");
            assert!((n[1] + n[3]).abs() < 1e-5, "{n:?}");
        }
    }

    #[test]
    fn each_view_plane_cuts_a_triangle_at_the_boundary() {
        for plane in 0..6 {
            let axis = plane / 2;
            let sign = if plane % 2 == 0 { -1.0 } else { 1.0 };
            // a triangle whose first vertex pokes out of the plane at 2 * sign along the axis
            let mut a = [0.0f32, 0.0, 0.0, 1.0, 10.0];
            a[axis] = 2.0 * sign;
            let mut b = [0.0f32, 0.0, 0.0, 1.0, 0.0];
            b[(axis + 1) % 3] = 0.5;
            let mut c = [0.0f32, 0.0, 0.0, 1.0, 0.0];
            c[(axis + 1) % 3] = -0.5;
            let mut v = verts(&[a, b, c]);
            let mut p = poly(3);
            let mut s = Vec::new();
            clip_polygon(&mut v, &VIEW, &mut p, &mut s);
            assert_eq!(p.len(), 4, "plane {plane}");
            for pv in &p {
                let vx = v.vertex(pv.index);
                assert!(vx[axis] * sign <= 1.0 + 1e-6, "plane {plane}");
            }
            // the new vertices are halfway from a (varying 10) to b or c (varying 0): at the
            // boundary coordinate 1 of 2, so t = 0.5 and the varying is 5
            let new: Vec<_> = p.iter().filter(|pv| pv.index >= 3).collect();
            assert_eq!(new.len(), 2);
            for pv in new {
                assert!((v.vertex(pv.index)[4] - 5.0).abs() < 1e-5);
            }
        }
    }

    #[test]
    fn user_plane_distance_is_honoured() {
        let planes = ClipPlanes { user_offset: 4, user_count: 1 };
        // the varying at 4 is the user plane distance
        let mut v = verts(&[[0.0, 0.0, 0.0, 1.0, -1.0], [0.5, 0.0, 0.0, 1.0, 1.0], [0.0, 0.5, 0.0, 1.0, 1.0]]);
        let mut p = poly(3);
        let mut s = Vec::new();
        clip_polygon(&mut v, &planes, &mut p, &mut s);
        assert_eq!(p.len(), 4);
        for pv in &p {
            assert!(v.vertex(pv.index)[4] >= -1e-6);
        }
    }

    #[test]
    fn polygon_crossing_w_zero_comes_out_with_positive_w() {
        let mut v = verts(&[[0.0, 0.0, 0.5, 1.0, 0.0], [0.0, 0.0, 0.5, -1.0, 0.0], [0.5, 0.5, 0.5, 1.0, 0.0]]);
        let mut p = poly(3);
        let mut s = Vec::new();
        clip_polygon(&mut v, &VIEW, &mut p, &mut s);
        assert!(p.len() >= 3);
        for pv in &p {
            assert!(v.vertex(pv.index)[3] > 0.0);
        }
    }

    #[test]
    fn edges_along_the_clip_plane_are_not_boundary_edges() {
        let mut v = verts(&[[2.0, 0.0, 0.0, 1.0, 0.0], [0.0, 0.5, 0.0, 1.0, 0.0], [0.0, -0.5, 0.0, 1.0, 0.0]]);
        let mut p = poly(3);
        let mut s = Vec::new();
        clip_polygon(&mut v, &VIEW, &mut p, &mut s);
        assert_eq!(p.len(), 4);
        let not_boundary = p.iter().filter(|pv| !pv.edge).count();
        assert_eq!(not_boundary, 1);
    }

    #[test]
    fn line_is_cut_at_both_ends() {
        let mut v = verts(&[[-3.0, 0.0, 0.0, 1.0, 0.0], [3.0, 0.0, 0.0, 1.0, 6.0]]);
        let (a, b) = clip_line(&mut v, &VIEW, 0, 1).unwrap();
        assert!((v.vertex(a)[0] + 1.0).abs() < 1e-6 && (v.vertex(a)[4] - 2.0).abs() < 1e-5);
        assert!((v.vertex(b)[0] - 1.0).abs() < 1e-6 && (v.vertex(b)[4] - 4.0).abs() < 1e-5);
        let mut v = verts(&[[-3.0, 2.0, 0.0, 1.0, 0.0], [3.0, 2.0, 0.0, 1.0, 6.0]]);
        assert!(clip_line(&mut v, &VIEW, 0, 1).is_none());
    }
}
