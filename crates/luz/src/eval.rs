//! Evaluators (OpenGL 1.5 section 5.1): glMap1/glMap2, glMapGrid1/glMapGrid2, glEvalCoord,
//! glEvalPoint, glEvalMesh and glGetMap, and the Bernstein polynomials behind them.
//!
//! In: typed, decoded arguments from the C boundary; glMap's control points already copied
//! out of the caller's memory and packed (k values per point, u outermost), or `None` for a
//! NULL pointer. Out: the maps and grids of `state.eval`, and vertices given to the immediate
//! mode (`Context::vertex`) exactly as glVertex gives them.
//!
//! Evaluation, as Mesa 22 does it (vbo_exec_eval.c, math/m_eval.c):
//! - a map's parameter is u' = (u − u1)/(u2 − u1) (equation 5.1), computed as (u − u1) times the
//!   reciprocal;
//! - a point of a curve or a surface comes from Horner's rule on the Bernstein form
//!   ([`horner_curve`], [`horner_surface`]); with GL_AUTO_NORMAL and a 2-D vertex map the point
//!   and both partial derivatives come from one de Casteljau reduction
//!   ([`de_casteljau_surface`]);
//! - the enabled maps give the vertex its colour, texture coordinates (unit 0) and normal in
//!   place of the current ones; GL_MAP*_VERTEX_4 wins over _VERTEX_3 and the highest enabled
//!   texture-coordinate map wins; the index maps are stored and queried but change nothing
//!   (luz draws in RGBA only, and Mesa evaluates no index either). The current values are not
//!   changed: Mesa restores them after each evaluated vertex, and so does luz;
//! - without an enabled vertex map glEvalCoord, glEvalPoint and glEvalMesh do nothing;
//! - the automatic normal is the normalised cross product of the partial derivatives; for a
//!   VERTEX_4 map the derivatives of (x, y, z)/w are taken as w ∂p/∂u − p ∂w/∂u (a positive
//!   multiple of them, w² times). The derivatives are taken with respect to u and v themselves:
//!   a reversed domain (u2 < u1) turns the normal round (newer Mesa does the same; Mesa 22
//!   ignores the domain's direction);
//! - glEvalMesh steps u and v by adding Δu, Δv to u1 + i1 Δu (Mesa's loops), and FILL draws
//!   each row as a GL_TRIANGLE_STRIP of the vertex pairs (u, v), (u, v + Δv): the quad strip of
//!   the spec's equivalent code, split as Mesa splits it.
//!
//! Invariants: errors change nothing; glMap, glMapGrid, glEvalMesh and glGetMap are refused
//! between glBegin and glEnd; glEvalCoord and glEvalPoint are allowed there.

use crate::context::Context;
use crate::get::GetValue;
use crate::state::current::CurrentAttribs;
use crate::state::eval::{Map1, Map2, MapKind, MapTarget, MAX_EVAL_ORDER};
use crate::state::raster::PrimitiveMode;
use crate::state::State;
use luz_core::{gl, GlError, GlResult, Vec3, Vec4};

/// The most vertices one glEvalMesh may make; beyond it the call is GL_OUT_OF_MEMORY.
const MAX_MESH_VERTICES: i64 = 1 << 24;

/// glEvalMesh's mode (GL_FILL is refused by glEvalMesh1 at the C boundary).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshMode {
    Point,
    Line,
    Fill,
}

impl MeshMode {
    pub fn from_gl(e: u32) -> Option<MeshMode> {
        Some(match e {
            gl::POINT => MeshMode::Point,
            gl::LINE => MeshMode::Line,
            gl::FILL => MeshMode::Fill,
            _ => return None,
        })
    }
}

/// glGetMap's query.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapQuery {
    Coeff,
    Order,
    Domain,
}

impl MapQuery {
    pub fn from_gl(e: u32) -> Option<MapQuery> {
        Some(match e {
            gl::COEFF => MapQuery::Coeff,
            gl::ORDER => MapQuery::Order,
            gl::DOMAIN => MapQuery::Domain,
            _ => return None,
        })
    }
}

// ---- Bernstein polynomials ----

/// The point Σ_i B_i^n(t) R_i, n = order − 1, of a curve with `order` control points of `k`
/// values (equation 5.1 with u' = t), into `out[..k]`. Horner's rule in s = 1 − t, building the
/// binomial coefficients on the way (C(n, i) = C(n, i − 1) (n − i + 1)/i):
/// acc = s R_0 + n t R_1, then acc = s acc + C(n, i) t^i R_i for i = 2..n.
pub fn horner_curve(points: &[f32], k: usize, order: usize, t: f32, out: &mut [f32]) {
    if order < 2 {
        out[..k].copy_from_slice(&points[..k]);
        return;
    }
    let s = 1.0 - t;
    let mut binom = (order - 1) as f32;
    for c in 0..k {
        out[c] = s * points[c] + binom * t * points[k + c];
    }
    let mut t_pow = t * t;
    for i in 2..order {
        binom *= (order - i) as f32;
        binom *= 1.0 / i as f32;
        let r = &points[i * k..(i + 1) * k];
        for c in 0..k {
            out[c] = s * out[c] + binom * t_pow * r[c];
        }
        t_pow *= t;
    }
}

/// The point Σ_i Σ_j B_i^n(u) B_j^m(v) R_ij of a tensor-product surface (equation 5.3), into
/// `out[..k]`: each row i (fixed u index) is a curve in v; their points are the control points
/// of a curve in u.
pub fn horner_surface(points: &[f32], k: usize, uorder: usize, vorder: usize, u: f32, v: f32, out: &mut [f32]) {
    let mut column = [0.0f32; MAX_EVAL_ORDER * 4];
    for i in 0..uorder {
        let row = &points[i * vorder * k..(i + 1) * vorder * k];
        horner_curve(row, k, vorder, v, &mut column[i * k..(i + 1) * k]);
    }
    horner_curve(&column, k, uorder, u, out);
}

/// A surface point with its partial derivatives, each `k` values long (up to 4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    pub p: [f32; 4],
    /// ∂p/∂u' and ∂p/∂v' divided by n and m (the degrees): directions, not lengths.
    pub du: [f32; 4],
    pub dv: [f32; 4],
}

/// De Casteljau's algorithm on a tensor-product surface (section 5.1): the net is reduced by
/// linear interpolation in u until two rows are left and in v until two columns are left; of
/// the last 2 x 2 net Q, the point is its bilinear interpolation, ∂p/∂u' ∝ (Q1· − Q0·) and
/// ∂p/∂v' ∝ (Q·1 − Q·0), each interpolated in the other parameter. An order-1 direction has
/// a zero derivative.
pub fn de_casteljau_surface(points: &[f32], k: usize, uorder: usize, vorder: usize, u: f32, v: f32) -> SurfacePoint {
    let (su, sv) = (1.0 - u, 1.0 - v);
    let mut out = SurfacePoint { p: [0.0, 0.0, 0.0, 1.0], du: [0.0; 4], dv: [0.0; 4] };
    let mut net = [0.0f32; MAX_EVAL_ORDER * MAX_EVAL_ORDER];
    for c in 0..k {
        for (n, r) in net.iter_mut().zip(points.iter().skip(c).step_by(k)).take(uorder * vorder) {
            *n = *r;
        }
        let at = |i: usize, j: usize| i * vorder + j;
        let mut rows = uorder;
        while rows > 2 {
            for i in 0..rows - 1 {
                for j in 0..vorder {
                    net[at(i, j)] = su * net[at(i, j)] + u * net[at(i + 1, j)];
                }
            }
            rows -= 1;
        }
        let mut cols = vorder;
        while cols > 2 {
            for i in 0..rows {
                for j in 0..cols - 1 {
                    net[at(i, j)] = sv * net[at(i, j)] + v * net[at(i, j + 1)];
                }
            }
            cols -= 1;
        }
        let q = |i: usize, j: usize| net[at(i.min(rows - 1), j.min(cols - 1))];
        let (q00, q01, q10, q11) = (q(0, 0), q(0, 1), q(1, 0), q(1, 1));
        out.p[c] = su * (sv * q00 + v * q01) + u * (sv * q10 + v * q11);
        out.du[c] = sv * (q10 - q00) + v * (q11 - q01);
        out.dv[c] = su * (q01 - q00) + u * (q11 - q10);
    }
    out
}

/// u' of equation 5.1 for the domain [u1, u2].
fn domain_param(u: f32, u1: f32, u2: f32) -> f32 {
    (u - u1) * (1.0 / (u2 - u1))
}

/// A 1-D map at `u`: its k values over the defaults (0, 0, 0, 1).
fn eval1(m: &Map1, k: usize, u: f32) -> [f32; 4] {
    let mut out = [0.0, 0.0, 0.0, 1.0];
    horner_curve(&m.points, k, m.order, domain_param(u, m.u1, m.u2), &mut out);
    out
}

/// A 2-D map at (u, v): its k values over the defaults (0, 0, 0, 1).
fn eval2(m: &Map2, k: usize, u: f32, v: f32) -> [f32; 4] {
    let mut out = [0.0, 0.0, 0.0, 1.0];
    let (u, v) = (domain_param(u, m.u1, m.u2), domain_param(v, m.v1, m.v2));
    horner_surface(&m.points, k, m.uorder, m.vorder, u, v, &mut out);
    out
}

/// The vertex of a 2-D vertex map at (u, v) and its automatic normal (section 5.1): the
/// normalised ∂p/∂u × ∂p/∂v (a zero vector stays zero).
fn eval2_with_normal(m: &Map2, k: usize, u: f32, v: f32) -> ([f32; 4], Vec3) {
    let (uu, vv) = (domain_param(u, m.u1, m.u2), domain_param(v, m.v1, m.v2));
    let SurfacePoint { p, mut du, mut dv } = de_casteljau_surface(&m.points, k, m.uorder, m.vorder, uu, vv);
    if k == 4 {
        for c in 0..3 {
            du[c] = du[c] * p[3] - du[3] * p[c];
            dv[c] = dv[c] * p[3] - dv[3] * p[c];
        }
    }
    let n = Vec3::new(du[0], du[1], du[2]).cross(Vec3::new(dv[0], dv[1], dv[2]));
    // ∂u'/∂u = 1/(u2 − u1), ∂v'/∂v = 1/(v2 − v1): only their sign survives normalisation.
    let scale = (1.0 / (m.u2 - m.u1)) * (1.0 / (m.v2 - m.v1));
    let n = Vec3::new(n.x * scale, n.y * scale, n.z * scale);
    let len2 = n.x * n.x + n.y * n.y + n.z * n.z;
    let n = if len2 != 0.0 {
        let inv = 1.0 / len2.sqrt();
        Vec3::new(n.x * inv, n.y * inv, n.z * inv)
    } else {
        n
    };
    (p, n)
}

/// The enabled texture-coordinate map of highest dimension.
fn tex_coord_map(enabled: impl Fn(MapKind) -> bool) -> Option<MapKind> {
    [MapKind::TexCoord4, MapKind::TexCoord3, MapKind::TexCoord2, MapKind::TexCoord1].into_iter().find(|&k| enabled(k))
}

/// The enabled vertex map, VERTEX_4 before VERTEX_3.
fn vertex_map(enabled: impl Fn(MapKind) -> bool) -> Option<MapKind> {
    [MapKind::Vertex4, MapKind::Vertex3].into_iter().find(|&k| enabled(k))
}

fn map1_enabled(s: &State, k: MapKind) -> bool {
    s.enabled_maps.contains(&k.map1_token())
}

fn map2_enabled(s: &State, k: MapKind) -> bool {
    s.enabled_maps.contains(&k.map2_token())
}

/// The glGet values of the evaluator state that is not an enable (table 6.26): the grids.
pub fn eval_state_value(s: &State, pname: u32) -> Option<GetValue> {
    let (g1, g2) = (&s.eval.grid1, &s.eval.grid2);
    Some(match pname {
        gl::MAP1_GRID_DOMAIN => GetValue::Floats(vec![g1.u1, g1.u2]),
        gl::MAP2_GRID_DOMAIN => GetValue::Floats(vec![g2.u1, g2.u2, g2.v1, g2.v2]),
        gl::MAP1_GRID_SEGMENTS => GetValue::Ints(vec![g1.n as i64]),
        gl::MAP2_GRID_SEGMENTS => GetValue::Ints(vec![g2.un as i64, g2.vn as i64]),
        _ => return None,
    })
}

fn valid_order(order: i32) -> bool {
    (1..=MAX_EVAL_ORDER as i32).contains(&order)
}

/// How many vertices a glEvalMesh over i1..=i2 (and j1..=j2) makes, refused when absurd.
fn mesh_size(i1: i32, i2: i32, j1: i32, j2: i32) -> GlResult<()> {
    let n = (i2 as i64 - i1 as i64 + 1).max(0).saturating_mul((j2 as i64 - j1 as i64 + 1).max(0));
    if n.saturating_mul(2) > MAX_MESH_VERTICES {
        return Err(GlError::OutOfMemory);
    }
    Ok(())
}

impl Context {
    /// glMap1 (section 5.1). `points` holds `order` packed control points (None: NULL);
    /// `stride` is the caller's, checked against k.
    pub fn map1(
        &mut self,
        kind: MapKind,
        u1: f32,
        u2: f32,
        stride: i32,
        order: i32,
        points: Option<&[f32]>,
    ) -> GlResult {
        self.outside_begin_end()?;
        let k = kind.components();
        if u1 == u2 || !valid_order(order) {
            return Err(GlError::InvalidValue);
        }
        let Some(points) = points else { return Err(GlError::InvalidValue) };
        if stride < k as i32 || points.len() != order as usize * k {
            return Err(GlError::InvalidValue);
        }
        // Mesa, after the GL 1.2.1 specification's section F.2.13: maps belong to unit 0.
        if self.state.textures.active != 0 {
            return Err(GlError::InvalidOperation);
        }
        self.state.eval.map1[kind.slot()] = Map1 { order: order as usize, u1, u2, points: points.into() };
        Ok(())
    }

    /// glMap2 (section 5.1). `points` holds `uorder * vorder` packed control points, u
    /// outermost (None: NULL).
    #[allow(clippy::too_many_arguments)]
    pub fn map2(
        &mut self,
        kind: MapKind,
        (u1, u2, ustride, uorder): (f32, f32, i32, i32),
        (v1, v2, vstride, vorder): (f32, f32, i32, i32),
        points: Option<&[f32]>,
    ) -> GlResult {
        self.outside_begin_end()?;
        let k = kind.components();
        if u1 == u2 || v1 == v2 || !valid_order(uorder) || !valid_order(vorder) {
            return Err(GlError::InvalidValue);
        }
        let Some(points) = points else { return Err(GlError::InvalidValue) };
        if ustride < k as i32 || vstride < k as i32 || points.len() != (uorder * vorder) as usize * k {
            return Err(GlError::InvalidValue);
        }
        if self.state.textures.active != 0 {
            return Err(GlError::InvalidOperation);
        }
        self.state.eval.map2[kind.slot()] =
            Map2 { uorder: uorder as usize, vorder: vorder as usize, u1, u2, v1, v2, points: points.into() };
        Ok(())
    }

    /// glMapGrid1.
    pub fn map_grid1(&mut self, n: i32, u1: f32, u2: f32) -> GlResult {
        self.outside_begin_end()?;
        if n < 1 {
            return Err(GlError::InvalidValue);
        }
        self.state.eval.grid1 = crate::state::eval::Grid1 { n, u1, u2 };
        Ok(())
    }

    /// glMapGrid2.
    pub fn map_grid2(&mut self, un: i32, u1: f32, u2: f32, vn: i32, v1: f32, v2: f32) -> GlResult {
        self.outside_begin_end()?;
        if un < 1 || vn < 1 {
            return Err(GlError::InvalidValue);
        }
        self.state.eval.grid2 = crate::state::eval::Grid2 { un, u1, u2, vn, v1, v2 };
        Ok(())
    }

    /// Gives the immediate mode a vertex at `p_obj` whose attributes are `cur`, then puts the
    /// current values back.
    fn vertex_with(&mut self, p_obj: Vec4, cur: CurrentAttribs) -> GlResult {
        let saved = std::mem::replace(&mut self.state.current, cur);
        let r = self.vertex(p_obj);
        self.state.current = saved;
        r
    }

    /// glEvalCoord1: a vertex from the enabled 1-D maps at u.
    pub fn eval_coord1(&mut self, u: f32) -> GlResult {
        if !self.in_begin_end() {
            return Ok(());
        }
        let s = &self.state;
        let on = |k| map1_enabled(s, k);
        let Some(vk) = vertex_map(on) else { return Ok(()) };
        let e = &s.eval;
        let mut cur = s.current;
        if on(MapKind::Color4) {
            cur.color = Vec4::from_array(eval1(e.map1(MapKind::Color4), 4, u));
        }
        if let Some(t) = tex_coord_map(on) {
            cur.tex_coords[0] = Vec4::from_array(eval1(e.map1(t), t.components(), u));
        }
        if on(MapKind::Normal) {
            let [x, y, z, _] = eval1(e.map1(MapKind::Normal), 3, u);
            cur.normal = Vec3::new(x, y, z);
        }
        let p = eval1(e.map1(vk), vk.components(), u);
        self.vertex_with(Vec4::from_array(p), cur)
    }

    /// glEvalCoord2: a vertex from the enabled 2-D maps at (u, v), with the automatic normal
    /// when GL_AUTO_NORMAL is on.
    pub fn eval_coord2(&mut self, u: f32, v: f32) -> GlResult {
        if !self.in_begin_end() {
            return Ok(());
        }
        let s = &self.state;
        let on = |k| map2_enabled(s, k);
        let Some(vk) = vertex_map(on) else { return Ok(()) };
        let e = &s.eval;
        let mut cur = s.current;
        if on(MapKind::Color4) {
            cur.color = Vec4::from_array(eval2(e.map2(MapKind::Color4), 4, u, v));
        }
        if let Some(t) = tex_coord_map(on) {
            cur.tex_coords[0] = Vec4::from_array(eval2(e.map2(t), t.components(), u, v));
        }
        if on(MapKind::Normal) {
            let [x, y, z, _] = eval2(e.map2(MapKind::Normal), 3, u, v);
            cur.normal = Vec3::new(x, y, z);
        }
        let p = if s.auto_normal {
            let (p, n) = eval2_with_normal(e.map2(vk), vk.components(), u, v);
            cur.normal = n;
            p
        } else {
            eval2(e.map2(vk), vk.components(), u, v)
        };
        self.vertex_with(Vec4::from_array(p), cur)
    }

    /// glEvalPoint1: glEvalCoord1 at u = i Δu + u1 of the grid.
    pub fn eval_point1(&mut self, i: i32) -> GlResult {
        let g = self.state.eval.grid1;
        self.eval_coord1(i as f32 * g.du() + g.u1)
    }

    /// glEvalPoint2: glEvalCoord2 at (i Δu + u1, j Δv + v1) of the grid.
    pub fn eval_point2(&mut self, i: i32, j: i32) -> GlResult {
        let g = self.state.eval.grid2;
        self.eval_coord2(i as f32 * g.du() + g.u1, j as f32 * g.dv() + g.v1)
    }

    /// glEvalMesh1 (POINT or LINE): the grid points i1..=i2 as points or one line strip.
    pub fn eval_mesh1(&mut self, mode: MeshMode, i1: i32, i2: i32) -> GlResult {
        self.outside_begin_end()?;
        if vertex_map(|k| map1_enabled(&self.state, k)).is_none() {
            return Ok(());
        }
        mesh_size(i1, i2, 0, 0)?;
        let prim = match mode {
            MeshMode::Point => PrimitiveMode::Points,
            MeshMode::Line | MeshMode::Fill => PrimitiveMode::LineStrip,
        };
        let g = self.state.eval.grid1;
        let du = g.du();
        let mut u = g.u1 + i1 as f32 * du;
        self.begin(prim)?;
        for _ in i1..=i2 {
            self.eval_coord1(u)?;
            u += du;
        }
        self.end()
    }

    /// glEvalMesh2: the grid points (i1..=i2) x (j1..=j2) as points, as line strips along u
    /// then along v, or as a triangle strip per row.
    pub fn eval_mesh2(&mut self, mode: MeshMode, i1: i32, i2: i32, j1: i32, j2: i32) -> GlResult {
        self.outside_begin_end()?;
        if vertex_map(|k| map2_enabled(&self.state, k)).is_none() {
            return Ok(());
        }
        mesh_size(i1, i2, j1, j2)?;
        let g = self.state.eval.grid2;
        let (du, dv) = (g.du(), g.dv());
        let u_first = g.u1 + i1 as f32 * du;
        let v_first = g.v1 + j1 as f32 * dv;
        match mode {
            MeshMode::Point => {
                self.begin(PrimitiveMode::Points)?;
                let mut v = v_first;
                for _ in j1..=j2 {
                    let mut u = u_first;
                    for _ in i1..=i2 {
                        self.eval_coord2(u, v)?;
                        u += du;
                    }
                    v += dv;
                }
                self.end()
            }
            MeshMode::Line => {
                let mut v = v_first;
                for _ in j1..=j2 {
                    self.begin(PrimitiveMode::LineStrip)?;
                    let mut u = u_first;
                    for _ in i1..=i2 {
                        self.eval_coord2(u, v)?;
                        u += du;
                    }
                    self.end()?;
                    v += dv;
                }
                let mut u = u_first;
                for _ in i1..=i2 {
                    self.begin(PrimitiveMode::LineStrip)?;
                    let mut v = v_first;
                    for _ in j1..=j2 {
                        self.eval_coord2(u, v)?;
                        v += dv;
                    }
                    self.end()?;
                    u += du;
                }
                Ok(())
            }
            MeshMode::Fill => {
                let mut v = v_first;
                for _ in j1..j2 {
                    self.begin(PrimitiveMode::TriangleStrip)?;
                    let mut u = u_first;
                    for _ in i1..=i2 {
                        self.eval_coord2(u, v)?;
                        self.eval_coord2(u, v + dv)?;
                        u += du;
                    }
                    self.end()?;
                    v += dv;
                }
                Ok(())
            }
        }
    }

    /// glGetMap: the control points (GL_COEFF), the order(s) or the domain of a map.
    pub fn get_map(&self, target: MapTarget, query: MapQuery) -> GlResult<GetValue> {
        self.outside_begin_end()?;
        let e = &self.state.eval;
        Ok(match (target, query) {
            (MapTarget::Map1(k), MapQuery::Coeff) => GetValue::Floats(e.map1(k).points.to_vec()),
            (MapTarget::Map2(k), MapQuery::Coeff) => GetValue::Floats(e.map2(k).points.to_vec()),
            (MapTarget::Map1(k), MapQuery::Order) => GetValue::Ints(vec![e.map1(k).order as i64]),
            (MapTarget::Map2(k), MapQuery::Order) => {
                let m = e.map2(k);
                GetValue::Ints(vec![m.uorder as i64, m.vorder as i64])
            }
            (MapTarget::Map1(k), MapQuery::Domain) => GetValue::Floats(vec![e.map1(k).u1, e.map1(k).u2]),
            (MapTarget::Map2(k), MapQuery::Domain) => {
                let m = e.map2(k);
                GetValue::Floats(vec![m.u1, m.u2, m.v1, m.v2])
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f32, b: f32) -> bool {
        (a - b).abs() <= 1e-6 * (1.0 + b.abs())
    }

    fn ctx() -> Context {
        let cfg = crate::ContextConfig {
            color: crate::ColorFormat::Rgba8,
            depth_bits: 0,
            stencil_bits: 0,
            accum_bits: 0,
            double_buffered: false,
        };
        Context::new(cfg, None)
    }

    fn enable(c: &mut Context, token: u32) {
        let cap = crate::enable::Cap::from_gl(token, 0).unwrap();
        c.set_enabled(cap, true).unwrap();
    }

    /// The vertices collected so far between glBegin and glEnd.
    fn input(c: &Context) -> &crate::state::current::VertexInput {
        &c.immediate.as_ref().unwrap().input
    }

    #[test]
    fn map_errors_change_nothing() {
        let mut c = ctx();
        let p = [0.0f32; 6];
        let v3 = MapKind::Vertex3;
        assert_eq!(c.map1(v3, 1.0, 1.0, 3, 2, Some(&p)), Err(GlError::InvalidValue));
        assert_eq!(c.map1(v3, 0.0, 1.0, 3, 0, Some(&p[..0])), Err(GlError::InvalidValue));
        assert_eq!(c.map1(v3, 0.0, 1.0, 3, 31, None), Err(GlError::InvalidValue));
        assert_eq!(c.map1(v3, 0.0, 1.0, 2, 2, None), Err(GlError::InvalidValue));
        assert_eq!(c.map1(v3, 0.0, 1.0, 3, 2, None), Err(GlError::InvalidValue));
        assert_eq!(c.map2(v3, (0.0, 1.0, 3, 1), (2.0, 2.0, 3, 2), Some(&p)), Err(GlError::InvalidValue));
        assert_eq!(c.map2(v3, (0.0, 1.0, 3, 1), (0.0, 1.0, 2, 2), Some(&p)), Err(GlError::InvalidValue));
        assert_eq!(c.map2(v3, (0.0, 1.0, 3, 1), (0.0, 1.0, 3, 31), Some(&p)), Err(GlError::InvalidValue));
        assert_eq!(c.map_grid1(0, 0.0, 1.0), Err(GlError::InvalidValue));
        assert_eq!(c.map_grid2(1, 0.0, 1.0, -1, 0.0, 1.0), Err(GlError::InvalidValue));
        c.state.textures.active = 1;
        assert_eq!(c.map1(v3, 0.0, 1.0, 3, 2, Some(&p)), Err(GlError::InvalidOperation));
        c.state.textures.active = 0;
        assert_eq!(c.state.eval, crate::state::eval::EvalState::default());
        c.begin(PrimitiveMode::Points).unwrap();
        assert_eq!(c.map1(v3, 0.0, 1.0, 3, 2, Some(&p)), Err(GlError::InvalidOperation));
        assert_eq!(c.map_grid1(4, 0.0, 1.0), Err(GlError::InvalidOperation));
        assert_eq!(c.eval_mesh1(MeshMode::Point, 0, 1), Err(GlError::InvalidOperation));
        let t = MapTarget::Map1(v3);
        assert_eq!(c.get_map(t, MapQuery::Order), Err(GlError::InvalidOperation));
        c.end().unwrap();
    }

    #[test]
    fn get_map_and_grid_values() {
        let mut c = ctx();
        let pts = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0];
        c.map2(MapKind::TexCoord2, (1.0, 3.0, 2, 2), (-1.0, 0.0, 2, 2), Some(&pts)).unwrap();
        let t = MapTarget::Map2(MapKind::TexCoord2);
        assert_eq!(c.get_map(t, MapQuery::Order), Ok(GetValue::Ints(vec![2, 2])));
        assert_eq!(c.get_map(t, MapQuery::Domain), Ok(GetValue::Floats(vec![1.0, 3.0, -1.0, 0.0])));
        assert_eq!(c.get_map(t, MapQuery::Coeff), Ok(GetValue::Floats(pts.to_vec())));
        let n = MapTarget::Map1(MapKind::Normal);
        assert_eq!(c.get_map(n, MapQuery::Coeff), Ok(GetValue::Floats(vec![0.0, 0.0, 1.0])));
        c.map_grid1(12, 0.5, 2.0).unwrap();
        c.map_grid2(3, 0.0, 1.0, 5, 2.0, -2.0).unwrap();
        assert_eq!(c.get(gl::MAP1_GRID_SEGMENTS).unwrap().to_ints(), vec![12]);
        assert_eq!(c.get(gl::MAP1_GRID_DOMAIN).unwrap().to_floats(), vec![0.5, 2.0]);
        assert_eq!(c.get(gl::MAP2_GRID_SEGMENTS).unwrap().to_ints(), vec![3, 5]);
        assert_eq!(c.get(gl::MAP2_GRID_DOMAIN).unwrap().to_floats(), vec![0.0, 1.0, 2.0, -2.0]);
        assert_eq!(c.get(gl::MAX_EVAL_ORDER).unwrap().to_ints(), vec![30]);
    }

    #[test]
    fn eval_coord1_makes_a_vertex_and_keeps_the_current_values() {
        let mut c = ctx();
        // A quadratic curve (0,0,0) (1,2,0) (4,0,0) over [2, 4]; colour from red to blue.
        let curve = [0.0, 0.0, 0.0, 1.0, 2.0, 0.0, 4.0, 0.0, 0.0];
        c.map1(MapKind::Vertex3, 2.0, 4.0, 3, 3, Some(&curve)).unwrap();
        c.map1(MapKind::Color4, 2.0, 4.0, 4, 2, Some(&[1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0])).unwrap();
        c.map1(MapKind::TexCoord1, 0.0, 1.0, 1, 1, Some(&[0.25])).unwrap();
        c.map1(MapKind::TexCoord2, 0.0, 1.0, 2, 1, Some(&[0.5, 0.75])).unwrap();
        c.begin(PrimitiveMode::Points).unwrap();
        c.eval_coord1(3.0).unwrap();
        assert!(input(&c).is_empty(), "no vertex map enabled: no vertex");
        c.end().unwrap();
        enable(&mut c, gl::MAP1_VERTEX_3);
        enable(&mut c, gl::MAP1_COLOR_4);
        enable(&mut c, gl::MAP1_TEXTURE_COORD_1);
        enable(&mut c, gl::MAP1_TEXTURE_COORD_2);
        c.begin(PrimitiveMode::Points).unwrap();
        let before = c.state.current;
        c.eval_coord1(3.0).unwrap();
        let i = input(&c);
        assert_eq!(i.position, vec![Vec4::new(1.5, 1.0, 0.0, 1.0)]);
        assert_eq!(i.color.to_vec(i.len()), vec![Vec4::new(0.5, 0.0, 0.5, 0.5)]);
        assert_eq!(i.tex_coords[0].to_vec(i.len()), vec![Vec4::new(0.5, 0.75, 0.0, 1.0)], "the highest texture map wins");
        assert_eq!(i.normal.to_vec(i.len()), vec![before.normal], "no normal map: the current normal");
        assert_eq!(c.state.current, before);
        c.end().unwrap();
    }

    #[test]
    fn vertex4_wins_and_auto_normal_of_a_plane() {
        let mut c = ctx();
        let plane = plane(3);
        c.map2(MapKind::Vertex3, (0.0, 1.0, 9, 2), (0.0, 1.0, 3, 3), Some(&plane.points)).unwrap();
        let w2: Vec<f32> = plane.points.chunks(3).flat_map(|p| [2.0 * p[0], 2.0 * p[1], 2.0, 2.0]).collect();
        c.map2(MapKind::Vertex4, (0.0, 1.0, 12, 2), (0.0, 1.0, 4, 3), Some(&w2)).unwrap();
        c.map_grid2(4, 0.0, 1.0, 2, 0.0, 1.0).unwrap();
        enable(&mut c, gl::MAP2_VERTEX_3);
        enable(&mut c, gl::AUTO_NORMAL);
        c.begin(PrimitiveMode::Points).unwrap();
        c.eval_point2(1, 1).unwrap();
        enable_in_begin(&mut c, gl::MAP2_VERTEX_4);
        c.eval_point2(2, 1).unwrap();
        let i = input(&c);
        assert_eq!(i.position, vec![Vec4::new(0.25, 0.5, 0.0, 1.0), Vec4::new(1.0, 1.0, 2.0, 2.0)]);
        assert_eq!(i.normal.to_vec(i.len()), vec![Vec3::new(0.0, 0.0, 1.0); 2]);
        c.end().unwrap();
    }

    /// Enables a map between glBegin and glEnd (glEnable is refused there), for the test only.
    fn enable_in_begin(c: &mut Context, token: u32) {
        c.state.enabled_maps.insert(token);
    }

    #[test]
    fn quadratic_bezier_at_half() {
        // (R0 + 2 R1 + R2)/4 = ((0 + 2 + 4)/4, (0 + 4 + 0)/4) = (1.5, 1).
        let pts = [0.0, 0.0, 1.0, 2.0, 4.0, 0.0];
        let mut out = [0.0; 2];
        horner_curve(&pts, 2, 3, 0.5, &mut out);
        assert_eq!(out, [1.5, 1.0]);
        horner_curve(&pts, 2, 3, 0.0, &mut out);
        assert_eq!(out, [0.0, 0.0]);
        horner_curve(&pts, 2, 3, 1.0, &mut out);
        assert_eq!(out, [4.0, 0.0]);
    }

    #[test]
    fn cubic_bezier_matches_bernstein_sum() {
        // B(t) = s^3 R0 + 3 s^2 t R1 + 3 s t^2 R2 + t^3 R3 at t = 0.25: s = 0.75,
        // weights 27/64, 27/64, 9/64, 1/64; for R = 1, 2, -1, 8: (27 + 54 - 9 + 8)/64 = 1.25.
        let mut out = [0.0];
        horner_curve(&[1.0, 2.0, -1.0, 8.0], 1, 4, 0.25, &mut out);
        assert!(close(out[0], 1.25), "{}", out[0]);
    }

    #[test]
    fn order_one_is_constant_and_high_orders_stay_exact_on_lines() {
        let mut out = [0.0; 3];
        horner_curve(&[3.0, 4.0, 5.0], 3, 1, 0.7, &mut out);
        assert_eq!(out, [3.0, 4.0, 5.0]);
        // Control points evenly spaced on a line give the line itself (linear precision).
        let pts: Vec<f32> = (0..MAX_EVAL_ORDER).map(|i| i as f32 / (MAX_EVAL_ORDER - 1) as f32).collect();
        let mut o = [0.0];
        for t in [0.0, 0.1, 0.5, 0.9, 1.0] {
            horner_curve(&pts, 1, MAX_EVAL_ORDER, t, &mut o);
            assert!((o[0] - t).abs() < 1e-5, "t {t}: {}", o[0]);
        }
    }

    #[test]
    fn domain_mapping() {
        assert_eq!(domain_param(3.0, 2.0, 6.0), 0.25);
        assert_eq!(domain_param(2.0, 2.0, 6.0), 0.0);
        assert_eq!(domain_param(6.0, 2.0, 6.0), 1.0);
        assert_eq!(domain_param(0.0, 1.0, -1.0), 0.5);
        let m = Map1 { order: 2, u1: 10.0, u2: 20.0, points: [0.0, 0.0, 0.0, 4.0, 8.0, 2.0].into() };
        assert_eq!(eval1(&m, 3, 15.0), [2.0, 4.0, 1.0, 1.0]);
    }

    /// A bilinear patch x = u', y = v', z = 0 over a 2 x 3 net (degree 1 in u, 2 in v).
    fn plane(k: usize) -> Map2 {
        let mut pts = Vec::new();
        for i in 0..2 {
            for j in 0..3 {
                pts.extend_from_slice(&[i as f32, j as f32 * 0.5, 0.0, 1.0][..k]);
            }
        }
        Map2 { uorder: 2, vorder: 3, u1: 0.0, u2: 1.0, v1: 0.0, v2: 1.0, points: pts.into() }
    }

    #[test]
    fn surface_point_and_auto_normal_of_a_plane() {
        let m = plane(3);
        assert_eq!(eval2(&m, 3, 0.25, 0.5), [0.25, 0.5, 0.0, 1.0]);
        let (p, n) = eval2_with_normal(&m, 3, 0.25, 0.5);
        assert_eq!(&p[..3], &[0.25, 0.5, 0.0]);
        // ∂p/∂u = (1, 0, 0), ∂p/∂v = (0, 1, 0): n = (0, 0, 1).
        assert_eq!((n.x, n.y, n.z), (0.0, 0.0, 1.0));
        // Reversing the v domain turns the normal round.
        let r = Map2 { v1: 1.0, v2: 0.0, ..plane(3) };
        let (_, n) = eval2_with_normal(&r, 3, 0.25, 0.5);
        assert_eq!((n.x, n.y, n.z), (0.0, 0.0, -1.0));
    }

    #[test]
    fn rational_auto_normal() {
        // The plane with every point's w = 2 (coordinates scaled by 2): the same surface.
        let mut m = plane(4);
        let pts: Vec<f32> = m.points.chunks(4).flat_map(|c| [2.0 * c[0], 2.0 * c[1], 0.0, 2.0]).collect();
        m.points = pts.into();
        let (p, n) = eval2_with_normal(&m, 4, 0.5, 0.5);
        assert_eq!(p, [1.0, 1.0, 0.0, 2.0]);
        assert_eq!((n.x, n.y, n.z), (0.0, 0.0, 1.0));
    }

    #[test]
    fn de_casteljau_agrees_with_horner() {
        // A bicubic by 2 x 4 x 3 net of arbitrary values, at several parameters.
        let (uo, vo, k) = (4, 3, 3);
        let pts: Vec<f32> = (0..uo * vo * k).map(|i| ((i * 37 % 11) as f32 - 5.0) * 0.3).collect();
        for (u, v) in [(0.0, 0.0), (0.3, 0.7), (1.0, 0.5), (0.5, 1.0)] {
            let mut h = [0.0; 4];
            horner_surface(&pts, k, uo, vo, u, v, &mut h);
            let d = de_casteljau_surface(&pts, k, uo, vo, u, v);
            for c in 0..k {
                assert!((h[c] - d.p[c]).abs() < 1e-5, "({u}, {v}) {c}: {} vs {}", h[c], d.p[c]);
            }
            // The u-derivative against a central difference: ∂p/∂u' = (uo − 1) du.
            let e = 1e-3;
            let (mut a, mut b) = ([0.0; 4], [0.0; 4]);
            horner_surface(&pts, k, uo, vo, u + e, v, &mut a);
            horner_surface(&pts, k, uo, vo, u - e, v, &mut b);
            for c in 0..k {
                let fd = (a[c] - b[c]) / (2.0 * e);
                assert!((fd - (uo - 1) as f32 * d.du[c]).abs() < 2e-2, "du {c}: {fd} vs {}", d.du[c]);
            }
        }
    }

    #[test]
    fn order_one_direction_has_no_derivative() {
        let pts = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0];
        let d = de_casteljau_surface(&pts, 3, 1, 2, 0.5, 0.5);
        assert_eq!(d.p[..3], [0.5, 0.0, 0.0]);
        assert_eq!(d.du[..3], [0.0, 0.0, 0.0]);
        assert_eq!(d.dv[..3], [1.0, 0.0, 0.0]);
    }

    #[test]
    fn mesh_sizes() {
        assert!(mesh_size(0, 10, 0, 10).is_ok());
        assert!(mesh_size(10, 0, 0, 10).is_ok());
        assert_eq!(mesh_size(i32::MIN, i32::MAX, 0, 0), Err(GlError::OutOfMemory));
        // 2^31 x 2^31 points: the count must not wrap around.
        assert_eq!(mesh_size(0, i32::MAX, 0, i32::MAX), Err(GlError::OutOfMemory));
        assert_eq!(mesh_size(i32::MIN, i32::MAX, i32::MIN, i32::MAX), Err(GlError::OutOfMemory));
    }
}
