//! From processed vertices to fragments: primitive assembly, facing, culling, clipping, the
//! viewport transform, polygon mode and offset, and rasterization (OpenGL 1.5 sections 2.11.1
//! (viewport), 2.12 (clipping), 2.14.1 (facing for two-sided lighting), 3.3-3.5 (points, lines,
//! polygons, culling, polygon mode, offset, stipple), table 2.6 (the provoking vertex)).
//!
//! In: a [`RenderSetup`] built once per draw and the draw's processed vertices. Out: fragment
//! batches handed, in primitive order, to the per-fragment stage of `luz-fragment`.
//! Invariants: facing is decided in window coordinates from the clipped polygon's signed area;
//! points and lines always take the front colours; flat shading takes every colour of the
//! primitive from its provoking vertex, chosen before clipping.
//!
//! Bounded work: every job is binned to the 64x64 tiles of the framebuffer ∩ scissor box and
//! traversed only inside a tile (triangles by spans of the tile, lines by their visible
//! columns, point squares by rows of the square ∩ tile), so the pixels visited per primitive
//! are at most the clip rectangle's, whatever the viewport (clamped to MAX_VIEWPORT_DIMS), point
//! size (capped at 255) or line width (capped at 255).
//!
//! In SELECT and FEEDBACK render modes ([`render_recorded`]) the primitives that survive
//! clipping and culling go to [`crate::select`] with their window coordinates instead of being
//! rasterized: filled polygons whole, polygons in LINE or POINT mode as their edges or vertices.

use super::assembly::{assemble, Prim};
use super::clip::{clip_line, clip_polygon, ClipPlanes, ClipVerts, PolyVertex};
use super::shade::{push_planes, shade_fragment, vertex_colors, ColorSlots, ShadeSetup};
use super::{DrawSetup, ProcessedVertices};
use crate::select::{FeedbackVertex, SelectFeedback};
use crate::state::raster::{FrontFace, PolygonMode, PrimitiveMode};
use luz_core::{Face, Vec4};
use luz_fragment::{FragmentBatch, FragmentPipeline, Framebuffer};
use luz_raster::{Plane, Rect, WinVertex};
use rayon::prelude::*;

/// Everything rasterization needs for one draw.
pub struct RenderSetup<'a> {
    pub draw: &'a DrawSetup,
    pub shade: ShadeSetup<'a>,
    pub ops: FragmentPipeline,
    /// Framebuffer ∩ scissor.
    pub clip_rect: Rect,
    /// Viewport centre and half size, depth range.
    pub vp_center: (f32, f32),
    pub vp_half: (f32, f32),
    pub depth_near: f32,
    pub depth_far: f32,
    pub front_face: FrontFace,
    pub cull: Option<Face>,
    pub mode_front: PolygonMode,
    pub mode_back: PolygonMode,
    pub two_side: bool,
    pub flat: bool,
    pub point_size: f32,
    pub point_size_min: f32,
    pub point_size_max: f32,
    pub line_width: f32,
    pub line_stipple: Option<luz_raster::LineStipple>,
    pub polygon_stipple: Option<[u32; 32]>,
    /// Polygon offset per mode (factor, units already times the minimum resolvable difference).
    pub offset_fill: Option<(f32, f64)>,
    pub offset_line: Option<(f32, f64)>,
    pub offset_point: Option<(f32, f64)>,
}

/// Side of a screen tile in pixels.
pub const TILE: i32 = 64;
/// How many primitives are set up before they are binned and rasterized.
const JOBS_PER_PASS: usize = 4096;

/// The coverage of one primitive, ready to traverse inside any tile.
enum Shape {
    Triangle(luz_raster::TriangleSetup),
    /// A segment and the line stipple counter at its first fragment.
    Line(luz_raster::LineSetup, u32),
    /// A point's square.
    Square(Rect),
}

/// A primitive after setup: what it covers, how its values vary, its polygon offset.
struct Job {
    shape: Shape,
    /// The first of its planes in the pass's arena.
    planes: u32,
    z_offset: f64,
    bounds: Rect,
}

/// Where a band of tiles sends its fragments: the framebuffer (or, for parallel bands, a band of it).
trait Target {
    fn process(&mut self, ops: &FragmentPipeline, batch: &FragmentBatch);
}

impl Target for Framebuffer {
    fn process(&mut self, ops: &FragmentPipeline, batch: &FragmentBatch) {
        luz_fragment::process(ops, self, batch);
    }
}

impl Target for luz_fragment::FramebufferView<'_> {
    fn process(&mut self, ops: &FragmentPipeline, batch: &FragmentBatch) {
        luz_fragment::process_view(ops, self, batch);
    }
}

/// Below this many (tile, primitive) pairs a pass runs on the calling thread: handing bands to
/// other threads costs more than it saves.
const PARALLEL_MIN_ENTRIES: usize = 48;

/// Rasterizes jobs inside tiles and shades their fragments into one target.
struct TileRaster<'r, 'a, T: Target + ?Sized> {
    rs: &'r RenderSetup<'a>,
    arena: &'r [Plane],
    target: &'r mut T,
    batch: FragmentBatch,
}

impl<T: Target + ?Sized> TileRaster<'_, '_, T> {
    fn raster_job(&mut self, job: &Job, tile: Rect) {
        let start = job.planes as usize;
        let arena = self.arena;
        let it = &arena[start..start + self.rs.shade.planes.count];
        let z_offset = job.z_offset;
        match &job.shape {
            // The polygon stipple applies to filled polygons only (section 3.5.2).
            Shape::Triangle(ts) => {
                let stipple = self.rs.polygon_stipple;
                ts.rasterize(tile, &mut |y, x0, x1| {
                    for x in x0..x1 {
                        if let Some(pattern) = &stipple {
                            if pattern[(y & 31) as usize] & (0x8000_0000u32 >> (x & 31)) == 0 {
                                continue;
                            }
                        }
                        self.emit(it, x, y, z_offset);
                    }
                })
            }
            Shape::Line(ls, counter) => {
                let mut c = *counter;
                let stipple = self.rs.line_stipple;
                ls.rasterize(tile, stipple, &mut c, &mut |x, y, _t| self.emit(it, x, y, z_offset));
            }
            // A point's planes are constants (its vertex's values), so every fragment of the
            // square has the same depth and colour, bit for bit: shade once, then only the
            // per-fragment operations run per pixel. The pixels visited are the square's part
            // inside this tile (already inside the framebuffer and scissor box).
            Shape::Square(r) => {
                let r = r.intersect(&tile);
                if r.is_empty() {
                    return;
                }
                let (z, c) = shade_fragment(&self.rs.shade, it, r.x0, r.y0, z_offset);
                let width = (r.x1 - r.x0) as usize;
                for y in r.y0..r.y1 {
                    let mut done = 0;
                    while done < width {
                        if self.batch.is_full() {
                            self.flush();
                        }
                        done += self.batch.push_run(r.x0 + done as i32, y, width - done, z, c);
                    }
                }
            }
        }
    }

    fn flush(&mut self) {
        if self.batch.len > 0 {
            self.target.process(&self.rs.ops, &self.batch);
            self.batch.clear();
        }
    }

    #[inline]
    fn emit(&mut self, it: &[Plane], x: i32, y: i32, z_offset: f64) {
        let (z, c) = shade_fragment(&self.rs.shade, it, x, y, z_offset);
        self.push_shaded(x, y, z, c);
    }

    #[inline]
    fn push_shaded(&mut self, x: i32, y: i32, z: f32, c: [f32; 4]) {
        if !self.batch.push(x, y, z, c) {
            self.flush();
            self.batch.push(x, y, z, c);
        }
    }
}

/// Sets primitives up in order, bins them into screen tiles, and rasterizes tile by tile: within
/// a tile the primitives keep their order, so every pixel sees its fragments in primitive order;
/// tiles do not overlap, so the order in which tiles are done does not change the image.
struct Raster<'s, 'a> {
    rs: &'s RenderSetup<'a>,
    fb: &'s mut Framebuffer,
    arena: Vec<Plane>,
    stipple_counter: u32,
    jobs: Vec<Job>,
    bins: Vec<Vec<u32>>,
    /// SELECT or FEEDBACK: where primitives go instead of the framebuffer.
    record: Option<&'s mut SelectFeedback>,
    /// The line stipple counter was reset since the last segment (LINE_RESET_TOKEN).
    stipple_reset: bool,
}

/// A processed vertex as selection and feedback see it.
fn feedback_vertex(rs: &RenderSetup, w: &WinVertex, v: &[f32], slots: ColorSlots, flat: Option<(Vec4, Vec4)>) -> FeedbackVertex {
    let color = match flat {
        Some((primary, _)) => primary,
        None => Vec4::new(v[slots.primary], v[slots.primary + 1], v[slots.primary + 2], v[slots.primary + 3]),
    };
    let tex = match rs.draw.layout.tex[0] {
        Some(t) => Vec4::new(v[t], v[t + 1], v[t + 2], v[t + 3]),
        None => Vec4::new(0.0, 0.0, 0.0, 1.0),
    };
    FeedbackVertex { win: [w.x, w.y, w.z, v[3]], color, tex }
}

impl Raster<'_, '_> {
    fn push(&mut self, job: Job) {
        if job.bounds.intersect(&self.rs.clip_rect).is_empty() {
            self.arena.truncate(job.planes as usize);
            return;
        }
        self.jobs.push(job);
        if self.jobs.len() >= JOBS_PER_PASS {
            self.finish_pass();
        }
    }

    /// Bins the jobs set up so far into tiles and rasterizes them. Tiles are aligned to the
    /// framebuffer's origin, so a row of tiles is a band of TILE framebuffer rows.
    fn finish_pass(&mut self) {
        if self.jobs.is_empty() {
            return;
        }
        let clip = self.rs.clip_rect;
        let (tx_first, ty_first) = (clip.x0.div_euclid(TILE), clip.y0.div_euclid(TILE));
        let cols = (clip.x1 - 1).div_euclid(TILE) - tx_first + 1;
        let rows = (clip.y1 - 1).div_euclid(TILE) - ty_first + 1;
        let tiles = (cols * rows) as usize;
        if self.bins.len() < tiles {
            self.bins.resize_with(tiles, Vec::new);
        }
        for b in &mut self.bins {
            b.clear();
        }
        for (j, job) in self.jobs.iter().enumerate() {
            let b = job.bounds.intersect(&clip);
            if b.is_empty() {
                continue;
            }
            let (tx0, tx1) = (b.x0.div_euclid(TILE) - tx_first, (b.x1 - 1).div_euclid(TILE) - tx_first);
            let (ty0, ty1) = (b.y0.div_euclid(TILE) - ty_first, (b.y1 - 1).div_euclid(TILE) - ty_first);
            for ty in ty0..=ty1 {
                for tx in tx0..=tx1 {
                    self.bins[(ty * cols + tx) as usize].push(j as u32);
                }
            }
        }
        let entries: usize = self.bins[..tiles].iter().map(Vec::len).sum();
        let (rs, arena, jobs, bins) = (self.rs, &self.arena[..], &self.jobs[..], &self.bins[..]);
        // One row of tiles: its jobs in order, into whatever holds those framebuffer rows.
        let row = |ty: i32, target: &mut dyn Target| {
            let mut band = TileRaster { rs, arena, target, batch: FragmentBatch::new() };
            for tx in 0..cols {
                let x0 = (tx_first + tx) * TILE;
                let y0 = (ty_first + ty) * TILE;
                let tile = Rect::new(x0, y0, x0 + TILE, y0 + TILE).intersect(&clip);
                for &j in &bins[(ty * cols + tx) as usize] {
                    band.raster_job(&jobs[j as usize], tile);
                }
            }
            band.flush();
        };
        if rows > 1 && entries >= PARALLEL_MIN_ENTRIES && rayon::current_num_threads() > 1 {
            // Rows of tiles are disjoint bands of the framebuffer: each thread owns its band, and
            // inside a band the primitives keep their order, so the image is the same whatever
            // the number of threads.
            let mut bands = self.fb.bands_mut(TILE as u32);
            let first = ty_first as usize;
            let inject_panic = crate::fault::take_band_panic();
            bands[first..first + rows as usize].par_iter_mut().enumerate().for_each(|(ty, view)| {
                assert!(!(inject_panic && ty == 0), "a band panic injected by a test");
                row(ty as i32, view)
            });
        } else {
            let fb: &mut Framebuffer = self.fb;
            for ty in 0..rows {
                row(ty, &mut *fb);
            }
        }
        self.jobs.clear();
        self.arena.clear();
    }

    fn to_window(&self, v: &[f32]) -> WinVertex {
        let rs = self.rs;
        let iw = 1.0 / v[3];
        WinVertex {
            x: v[0] * iw * rs.vp_half.0 + rs.vp_center.0,
            y: v[1] * iw * rs.vp_half.1 + rs.vp_center.1,
            z: (v[2] * iw) * 0.5 * (rs.depth_far - rs.depth_near) + 0.5 * (rs.depth_far + rs.depth_near),
            inv_w: iw,
        }
    }

    fn triangle(&mut self, w: [WinVertex; 3], data: [&[f32]; 3], slots: ColorSlots, flat: Option<(Vec4, Vec4)>, z_offset: f64) {
        let Some(ts) = luz_raster::setup_triangle(&w) else { return };
        let l = &self.rs.draw.layout;
        let planes = push_planes(&mut self.arena, &self.rs.shade.planes, l, &data, slots, flat, ts.inv_w_plane(), ts.z_plane(), &|a| ts.plane(a));
        let bounds = ts.bounds();
        self.push(Job { shape: Shape::Triangle(ts), planes, z_offset, bounds });
    }

    fn line(&mut self, a: &[f32], b: &[f32], slots: ColorSlots, flat: Option<(Vec4, Vec4)>, z_offset: f64) {
        let wa = self.to_window(a);
        let wb = self.to_window(b);
        if self.record.is_some() {
            let (fa, fb) = (feedback_vertex(self.rs, &wa, a, slots, flat), feedback_vertex(self.rs, &wb, b, slots, flat));
            let reset = std::mem::take(&mut self.stipple_reset);
            if let Some(rec) = self.record.as_deref_mut() {
                rec.line(&fa, &fb, reset);
            }
            return;
        }
        let Some(ls) = luz_raster::setup_line(&wa, &wb, self.rs.line_width) else { return };
        // Values along the segment are linear in t, the parameter of the pixel centre projected
        // onto the segment in window space: t(px, py) = ((p - a) · (b - a)) / |b - a|².
        let (dx, dy) = ((wb.x - wa.x) as f64, (wb.y - wa.y) as f64);
        let len2 = dx * dx + dy * dy;
        let start = self.stipple_counter;
        let steps = ls.fragment_count();
        self.stipple_counter = match self.rs.line_stipple {
            Some(st) => ((start as u64 + steps as u64) % (16 * st.factor as u64)) as u32,
            None => start.wrapping_add(steps),
        };
        if len2 == 0.0 {
            return;
        }
        let tp = Plane { a: dx / len2, b: dy / len2, c: -(wa.x as f64 * dx + wa.y as f64 * dy) / len2 };
        let along = |v0: f64, v1: f64| Plane { a: (v1 - v0) * tp.a, b: (v1 - v0) * tp.b, c: v0 + (v1 - v0) * tp.c };
        let l = &self.rs.draw.layout;
        let (iwa, iwb) = (wa.inv_w as f64, wb.inv_w as f64);
        let planes = push_planes(
            &mut self.arena,
            &self.rs.shade.planes,
            l,
            &[a, b],
            slots,
            flat,
            along(iwa, iwb),
            along(wa.z as f64, wb.z as f64),
            &|v| along(v[0] as f64 * iwa, v[1] as f64 * iwb),
        );
        let bounds = ls.bounds();
        self.push(Job { shape: Shape::Line(ls, start), planes, z_offset, bounds });
    }

    fn point(&mut self, v: &[f32], slots: ColorSlots, z_offset: f64) {
        let rs = self.rs;
        let w = self.to_window(v);
        if self.record.is_some() {
            let fv = feedback_vertex(rs, &w, v, slots, None);
            if let Some(rec) = self.record.as_deref_mut() {
                rec.point(&fv);
            }
            return;
        }
        let mut size = rs.point_size;
        if let Some(off) = rs.draw.layout.point_size {
            size *= v[off];
        }
        let size = clamp_point_size(size, rs.point_size_min, rs.point_size_max);
        let rect = luz_raster::point_rect(&w, size);
        if rect.is_empty() {
            return;
        }
        let l = &rs.draw.layout;
        let colors = vertex_colors(v, slots);
        // A point's values are the vertex's everywhere: constant planes with 1/w = 1.
        let planes = push_planes(
            &mut self.arena,
            &rs.shade.planes,
            l,
            &[v],
            slots,
            Some(colors),
            Plane::constant(1.0),
            Plane::constant(w.z as f64),
            &|a| Plane::constant(a[0] as f64),
        );
        self.push(Job { shape: Shape::Square(rect), planes, z_offset, bounds: rect });
    }

    fn polygon(&mut self, verts: &mut ClipVerts, planes: &ClipPlanes, poly: &mut Vec<PolyVertex>, scratch: &mut Vec<PolyVertex>, provoking: u32) {
        let rs = self.rs;
        let l = &rs.draw.layout;
        // Flat colours come from the provoking vertex as it was before clipping.
        let provoking_row: Vec<f32> = verts.vertex(provoking as usize).to_vec();
        clip_polygon(verts, planes, poly, scratch);
        let n = poly.len();
        if n < 3 {
            return;
        }
        let win: Vec<WinVertex> = poly.iter().map(|p| self.to_window(verts.vertex(p.index))).collect();
        let mut area2 = 0.0f64;
        for i in 0..n {
            let j = (i + 1) % n;
            area2 += win[i].x as f64 * win[j].y as f64 - win[j].x as f64 * win[i].y as f64;
        }
        let ccw = area2 > 0.0;
        let front = ccw == (rs.front_face == FrontFace::Ccw);
        match rs.cull {
            Some(Face::FrontAndBack) => return,
            Some(Face::Front) if front => return,
            Some(Face::Back) if !front => return,
            _ => {}
        }
        let slots = ColorSlots::for_face(l, !front && rs.two_side);
        let flat = rs.flat.then(|| vertex_colors(&provoking_row, slots));
        let mode = if front { rs.mode_front } else { rs.mode_back };
        if mode == PolygonMode::Fill && self.record.is_some() {
            let fv: Vec<FeedbackVertex> =
                poly.iter().zip(&win).map(|(p, w)| feedback_vertex(rs, w, verts.vertex(p.index), slots, flat)).collect();
            if let Some(rec) = self.record.as_deref_mut() {
                rec.polygon(&fv);
            }
            return;
        }
        let offset_for = |o: Option<(f32, f64)>| -> f64 {
            let Some((factor, units)) = o else { return 0.0 };
            let slope = luz_raster::setup_triangle(&[win[0], win[1], win[2]]).map(|t| t.max_depth_slope()).unwrap_or(0.0);
            factor as f64 * slope as f64 + units
        };
        match mode {
            PolygonMode::Fill => {
                let z_offset = offset_for(rs.offset_fill);
                for i in 1..n - 1 {
                    let (a, b, c) = (poly[0].index, poly[i].index, poly[i + 1].index);
                    let data = [verts.vertex(a), verts.vertex(b), verts.vertex(c)];
                    self.triangle([win[0], win[i], win[i + 1]], data, slots, flat, z_offset);
                }
            }
            PolygonMode::Line => {
                let z_offset = offset_for(rs.offset_line);
                self.stipple_counter = 0;
                self.stipple_reset = true;
                for k in 0..n {
                    if poly[k].edge {
                        let (a, b) = (poly[k].index, poly[(k + 1) % n].index);
                        let (va, vb) = (verts.vertex(a).to_vec(), verts.vertex(b).to_vec());
                        self.line(&va, &vb, slots, flat, z_offset);
                    }
                }
            }
            PolygonMode::Point => {
                let z_offset = offset_for(rs.offset_point);
                for p in poly.iter() {
                    if p.edge {
                        let v = verts.vertex(p.index).to_vec();
                        let mut v2 = v.clone();
                        if let Some((pc, sc)) = flat {
                            v2[slots.primary..slots.primary + 4].copy_from_slice(&pc.to_array());
                            v2[slots.secondary..slots.secondary + 4].copy_from_slice(&sc.to_array());
                        }
                        self.point(&v2, slots, z_offset);
                    }
                }
            }
        }
    }
}

/// The derived point size clamped to [POINT_SIZE_MIN, POINT_SIZE_MAX] (GL 1.4 section 3.3) the
/// way Mesa clamps it, with no ordering between the bounds asked for: a size not above the
/// minimum is the minimum, else a size above the maximum is the maximum. So the minimum wins when
/// it is above the maximum (legal state), and a NaN size becomes the minimum. The result is then
/// capped at luz's largest point ([`crate::limits::MAX_POINT_SIZE`], what GL_POINT_SIZE_RANGE
/// reports, as llvmpipe caps at its own); a NaN that remains (a NaN minimum) is rasterized as
/// one pixel ([`luz_raster::point_size_pixels`]), as Mesa draws it. Never panics.
pub(crate) fn clamp_point_size(size: f32, min: f32, max: f32) -> f32 {
    let s = if size > min {
        if size > max {
            max
        } else {
            size
        }
    } else {
        min
    };
    if s > crate::limits::MAX_POINT_SIZE {
        crate::limits::MAX_POINT_SIZE
    } else {
        s
    }
}

/// Rasterizes the primitives `mode` makes of the vertices `idx` (indices into `pv`).
pub fn render(rs: &RenderSetup, fb: &mut Framebuffer, mode: PrimitiveMode, pv: &mut ProcessedVertices, idx: &[u32]) {
    if rs.clip_rect.is_empty() {
        return;
    }
    render_into(rs, fb, None, mode, pv, idx);
}

/// As [`render`] in SELECT or FEEDBACK mode: the primitives go to `rec` (the scissor box and
/// the framebuffer's bounds do not apply) and no fragment is made.
pub fn render_recorded(rs: &RenderSetup, fb: &mut Framebuffer, rec: &mut SelectFeedback, mode: PrimitiveMode, pv: &mut ProcessedVertices, idx: &[u32]) {
    render_into(rs, fb, Some(rec), mode, pv, idx);
}

fn render_into(rs: &RenderSetup, fb: &mut Framebuffer, record: Option<&mut SelectFeedback>, mode: PrimitiveMode, pv: &mut ProcessedVertices, idx: &[u32]) {
    let l = &rs.draw.layout;
    let planes = ClipPlanes { user_offset: l.user_clip, user_count: l.user_clip_count };
    let front_slots = ColorSlots::for_face(l, false);
    let mut r = Raster { rs, fb, arena: Vec::new(), stipple_counter: 0, jobs: Vec::new(), bins: Vec::new(), record, stipple_reset: false };
    let edges = &pv.edge;
    let verts = &mut pv.verts;
    let mut poly = Vec::with_capacity(16);
    let mut scratch = Vec::with_capacity(16);
    assemble(mode, idx, &|i| edges.get(i as usize).copied().unwrap_or(true), &mut |prim| match prim {
        Prim::Point(i) => {
            let v = verts.vertex(i as usize);
            if planes.outcode(v) == 0 {
                let v = v.to_vec();
                r.point(&v, front_slots, 0.0);
            }
        }
        Prim::Line { a, b, provoking, first_of_primitive } => {
            if first_of_primitive {
                r.stipple_counter = 0;
                r.stipple_reset = true;
            }
            let flat = rs.flat.then(|| vertex_colors(verts.vertex(provoking as usize), front_slots));
            if let Some((ca, cb)) = clip_line(verts, &planes, a as usize, b as usize) {
                let (va, vb) = (verts.vertex(ca).to_vec(), verts.vertex(cb).to_vec());
                r.line(&va, &vb, front_slots, flat, 0.0);
            }
        }
        Prim::Polygon { verts: pverts, edges: pedges, provoking } => {
            poly.clear();
            poly.extend(pverts.iter().zip(pedges.iter()).map(|(&index, &edge)| PolyVertex { index: index as usize, edge }));
            r.polygon(verts, &planes, &mut poly, &mut scratch, provoking);
        }
    });
    r.finish_pass();
}

#[cfg(test)]
mod tests {
    use super::clamp_point_size;

    #[test]
    fn point_size_clamp_is_mesas_and_never_panics() {
        // The sizes llvmpipe draws (measured): min 20 above max 5 keeps 20 for small sizes.
        assert_eq!(clamp_point_size(10.0, 20.0, 5.0), 20.0);
        assert_eq!(clamp_point_size(30.0, 20.0, 5.0), 5.0);
        assert_eq!(clamp_point_size(3.0, 20.0, 5.0), 20.0);
        // Above luz's range: capped at 255, whatever the bounds ask.
        assert_eq!(clamp_point_size(1e30, 0.0, 255.0), 255.0);
        assert_eq!(clamp_point_size(10.0, 300.0, 400.0), 255.0);
        assert_eq!(clamp_point_size(f32::INFINITY, 0.0, f32::INFINITY), 255.0);
        // NaN: a NaN size is the minimum; a NaN maximum lets the size through; a NaN minimum
        // stays NaN (one pixel).
        assert_eq!(clamp_point_size(f32::NAN, 0.0, 255.0), 0.0);
        assert_eq!(clamp_point_size(10.0, 0.0, f32::NAN), 10.0);
        assert!(clamp_point_size(10.0, f32::NAN, 255.0).is_nan());
        assert_eq!(luz_raster::point_size_pixels(clamp_point_size(10.0, f32::NAN, 255.0)), 1);
    }
}
