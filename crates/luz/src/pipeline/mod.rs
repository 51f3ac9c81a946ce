//! The draw path: from object-space vertices to fragments in the framebuffer.
//!
//! 1. [`DrawSetup::new`] digests the state once per draw: the matrices, the lighting setup, the
//!    texture units in use, and the [`Layout`] of the values each vertex carries.
//! 2. [`process_vertices`] runs the vertex stage in batches (section 2.10-2.14): transform,
//!    normals, lighting, texture coordinates, fog coordinate, user clip distances.
//! 3. [`render`] assembles primitives ([`assembly`]), decides facing, culls, clips ([`clip`]),
//!    maps to window coordinates and rasterizes ([`raster`]), and shades fragments ([`shade`])
//!    into the per-fragment stage of `luz-fragment`.
//!
//! Invariant: no loop over vertices or fragments reads GL state: each reads only the setup
//! built before it.

pub mod assembly;
pub mod clip;
pub mod raster;
pub mod shade;

use crate::alloc;
use crate::limits::{MAX_CLIP_PLANES, MAX_TEXTURE_UNITS};
use crate::state::current::VertexInput;
use crate::state::{FogCoordSource, State};
use clip::ClipVerts;
use luz_core::{GlError, GlResult, Mat4, Vec3, Vec4};
use std::ops::Range;
use luz_vertex::{LightingSetup, LitColors, TexGenMode, TexGenState};

/// Where each value sits in a processed vertex (offsets in floats).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    pub stride: usize,
    /// User clip distances: `user_clip..user_clip + user_clip_count`.
    pub user_clip: usize,
    pub user_clip_count: usize,
    pub front_primary: usize,
    pub front_secondary: usize,
    /// Back colours, when two-sided lighting is in effect.
    pub back: Option<(usize, usize)>,
    pub tex: [Option<usize>; MAX_TEXTURE_UNITS],
    pub fog: Option<usize>,
    pub point_size: Option<usize>,
}

/// What the vertex stage needs, digested from the state.
pub struct DrawSetup {
    pub layout: Layout,
    pub eye_from_object: Mat4,
    pub clip_from_eye: Mat4,
    pub clip_from_object: Mat4,
    /// Inverse transpose of the modelview's 3x3 (section 2.11.3).
    pub normal_from_object: Mat4,
    pub needs_eye: bool,
    pub needs_normals: bool,
    pub normalize: bool,
    /// GL_RESCALE_NORMAL's factor (1 when off or when GL_NORMALIZE is on).
    pub rescale: f32,
    pub lighting: Option<LightingSetup>,
    pub texgen: [Option<TexGenState>; MAX_TEXTURE_UNITS],
    pub tex_matrix: [Option<Mat4>; MAX_TEXTURE_UNITS],
    /// Enabled user clip planes in eye space.
    pub user_planes: Vec<Vec4>,
    pub fog_source: Option<FogCoordSource>,
    pub point_attenuation: Option<[f32; 3]>,
}

impl DrawSetup {
    pub fn new(st: &State, points: bool) -> DrawSetup {
        let t = &st.transform;
        let eye_from_object = *t.modelview.top();
        let clip_from_eye = *t.projection.top();
        let clip_from_object = clip_from_eye.mul(&eye_from_object);
        let lighting_on = st.lighting.enabled;
        let two_side = lighting_on && st.lighting.model.two_side;

        let mut texgen: [Option<TexGenState>; MAX_TEXTURE_UNITS] = Default::default();
        let mut tex_matrix: [Option<Mat4>; MAX_TEXTURE_UNITS] = Default::default();
        let mut needs_normals = lighting_on;
        let mut needs_eye = lighting_on;
        for u in 0..MAX_TEXTURE_UNITS {
            if st.textures.units[u].active_target().is_none() {
                continue;
            }
            let g = &st.texgen[u];
            let any = [&g.s, &g.t, &g.r, &g.q].iter().any(|c| c.enabled);
            if any {
                for c in [&g.s, &g.t, &g.r, &g.q] {
                    if c.enabled {
                        needs_eye |= c.mode != TexGenMode::ObjectLinear;
                        needs_normals |= matches!(c.mode, TexGenMode::SphereMap | TexGenMode::ReflectionMap | TexGenMode::NormalMap);
                    }
                }
                texgen[u] = Some(g.clone());
            }
            let m = *t.texture[u].top();
            tex_matrix[u] = (m != Mat4::IDENTITY).then_some(m);
        }
        let user_planes: Vec<Vec4> =
            (0..MAX_CLIP_PLANES).filter(|&i| t.clip_enabled[i]).map(|i| t.clip_planes[i]).collect();
        needs_eye |= !user_planes.is_empty();
        let fog_source = st.fog.enabled.then_some(st.fog.source);
        needs_eye |= fog_source == Some(FogCoordSource::FragmentDepth);
        let r = &st.raster;
        let point_attenuation = (points && r.point_distance_attenuation != [1.0, 0.0, 0.0]).then_some(r.point_distance_attenuation);
        needs_eye |= point_attenuation.is_some();

        // The layout: position, user distances, colours, texture coordinates, fog, point size.
        let mut off = 4;
        let user_clip = off;
        off += user_planes.len();
        let front_primary = off;
        let front_secondary = off + 4;
        off += 8;
        let back = if two_side {
            let b = (off, off + 4);
            off += 8;
            Some(b)
        } else {
            None
        };
        let mut tex = [None; MAX_TEXTURE_UNITS];
        for (u, slot) in tex.iter_mut().enumerate() {
            if st.textures.units[u].active_target().is_some() {
                *slot = Some(off);
                off += 4;
            }
        }
        let fog = fog_source.map(|_| {
            off += 1;
            off - 1
        });
        let point_size = point_attenuation.map(|_| {
            off += 1;
            off - 1
        });
        let layout = Layout {
            stride: off,
            user_clip,
            user_clip_count: user_planes.len(),
            front_primary,
            front_secondary,
            back,
            tex,
            fog,
            point_size,
        };
        let normal_from_object = eye_from_object.normal_matrix();
        let normalize = t.normalize;
        let rescale = if t.rescale_normal && !t.normalize {
            // Section 2.11.3: f = 1 / sqrt(m31² + m32² + m33²) of the inverse modelview, whose
            // third row is the third column of its transpose, the normal matrix.
            let (a, b, c) = (normal_from_object.at(0, 2), normal_from_object.at(1, 2), normal_from_object.at(2, 2));
            let len = (a * a + b * b + c * c).sqrt();
            if len > 0.0 {
                1.0 / len
            } else {
                1.0
            }
        } else {
            1.0
        };
        DrawSetup {
            layout,
            eye_from_object,
            clip_from_eye,
            clip_from_object,
            normal_from_object,
            needs_eye,
            needs_normals,
            normalize,
            rescale,
            lighting: lighting_on.then(|| LightingSetup::new(&st.lighting)),
            texgen,
            tex_matrix,
            user_planes,
            fog_source,
            point_attenuation,
        }
    }
}

/// Vertices after the vertex stage, in clip space, with their edge flags.
#[derive(Clone, Debug, Default)]
pub struct ProcessedVertices {
    pub verts: ClipVerts,
    pub edge: Vec<bool>,
}

/// Scratch space reused between draws: the eye-space values and lit colours of one batch, and
/// the batch's values of the constant input columns.
#[derive(Default)]
pub struct DrawCache {
    pub p_eye: Vec<Vec4>,
    pub n_eye: Vec<Vec3>,
    pub lit: Vec<LitColors>,
    pub tex: Vec<Vec4>,
    pub normal_in: Vec<Vec3>,
    pub color_in: Vec<Vec4>,
    pub tex_in: Vec<Vec4>,
}

/// The most vertices the vertex stage works on at once (its scratch space is this long).
const BATCH: usize = 1024;

/// The vertex stage over all of `input`, appended to `out`.
pub fn process_vertices(setup: &DrawSetup, input: &VertexInput, cache: &mut DrawCache, out: &mut ProcessedVertices) -> GlResult {
    process_range(setup, input, 0..input.len(), cache, out)
}

/// The vertex stage over vertices `range` of `input`, appended to `out` in batches of
/// [`BATCH`]; GL_OUT_OF_MEMORY (and `out` unchanged) when there is no room for the result.
pub fn process_range(
    setup: &DrawSetup,
    input: &VertexInput,
    range: Range<usize>,
    cache: &mut DrawCache,
    out: &mut ProcessedVertices,
) -> GlResult {
    let l = &setup.layout;
    if out.verts.stride != l.stride {
        out.verts = ClipVerts::new(l.stride);
        out.edge.clear();
    }
    let n = range.len();
    let floats = n.checked_mul(l.stride).ok_or(GlError::OutOfMemory)?;
    alloc::reserve(&mut out.verts.data, floats)?;
    alloc::reserve(&mut out.edge, n)?;
    let base = out.verts.data.len();
    out.verts.data.resize(base + floats, 0.0);
    out.edge.extend(range.clone().map(|i| input.edge_flag[i]));
    let mut start = range.start;
    while start < range.end {
        let end = (start + BATCH).min(range.end);
        let row0 = base + (start - range.start) * l.stride;
        let rows = &mut out.verts.data[row0..row0 + (end - start) * l.stride];
        process_batch(setup, input, start..end, cache, rows);
        start = end;
    }
    Ok(())
}

/// The vertex stage over vertices `range` of `input` (at most [`BATCH`]), into `rows` (one
/// row of the layout's stride per vertex).
fn process_batch(setup: &DrawSetup, input: &VertexInput, range: Range<usize>, cache: &mut DrawCache, rows: &mut [f32]) {
    let n = range.len();
    let l = &setup.layout;
    let DrawCache { p_eye, n_eye, lit, tex, normal_in, color_in, tex_in } = cache;
    let position = &input.position[range.clone()];

    // Positions.
    for (i, p) in position.iter().enumerate() {
        let c = setup.clip_from_object.transform(*p);
        rows[i * l.stride..i * l.stride + 4].copy_from_slice(&c.to_array());
    }
    p_eye.clear();
    if setup.needs_eye {
        p_eye.extend(position.iter().map(|p| setup.eye_from_object.transform(*p)));
    }
    n_eye.clear();
    if setup.needs_normals {
        let normals = input.normal.slice(range.clone(), normal_in);
        n_eye.extend(normals.iter().map(|n| {
            let v = setup.normal_from_object.transform_dir(*n);
            if setup.normalize {
                v.normalize()
            } else {
                v * setup.rescale
            }
        }));
    }

    // User clip distances (section 2.12): p_eye · plane_eye.
    for (k, plane) in setup.user_planes.iter().enumerate() {
        for i in 0..n {
            rows[i * l.stride + l.user_clip + k] = p_eye[i].dot(*plane);
        }
    }

    // Colours.
    match &setup.lighting {
        Some(ls) => {
            let colors = input.color.slice(range.clone(), color_in);
            lit.clear();
            lit.resize(n, LitColors::unlit(Vec4::ZERO));
            luz_vertex::light_vertices(ls, p_eye, n_eye, colors, lit);
            for (i, c) in lit.iter().enumerate() {
                let r = &mut rows[i * l.stride..(i + 1) * l.stride];
                r[l.front_primary..l.front_primary + 4].copy_from_slice(&c.front_primary.to_array());
                r[l.front_secondary..l.front_secondary + 4].copy_from_slice(&c.front_secondary.to_array());
                if let Some((bp, bs)) = l.back {
                    r[bp..bp + 4].copy_from_slice(&c.back_primary.to_array());
                    r[bs..bs + 4].copy_from_slice(&c.back_secondary.to_array());
                }
            }
        }
        None => {
            // Section 2.14.6: colours are clamped to [0, 1] whether or not they were lit.
            for (i, v) in range.clone().enumerate() {
                let r = &mut rows[i * l.stride..(i + 1) * l.stride];
                r[l.front_primary..l.front_primary + 4].copy_from_slice(&input.color[v].clamp01().to_array());
                r[l.front_secondary..l.front_secondary + 4]
                    .copy_from_slice(&input.secondary_color[v].clamp01().to_array());
            }
        }
    }

    // Texture coordinates: generation, then the texture matrix (section 2.11.4).
    for u in 0..MAX_TEXTURE_UNITS {
        let Some(off) = l.tex[u] else { continue };
        tex.clear();
        tex.extend_from_slice(input.tex_coords[u].slice(range.clone(), tex_in));
        if let Some(g) = &setup.texgen[u] {
            tex_in.clear();
            tex_in.extend_from_slice(tex);
            luz_vertex::generate_tex_coords(g, position, p_eye, n_eye, tex_in, tex);
        }
        if let Some(m) = &setup.tex_matrix[u] {
            for t in tex.iter_mut() {
                *t = m.transform(*t);
            }
        }
        for (i, t) in tex.iter().enumerate() {
            rows[i * l.stride + off..i * l.stride + off + 4].copy_from_slice(&t.to_array());
        }
    }

    // Fog coordinate (section 3.10): the glFogCoord value, or the eye-space distance, which
    // luz approximates by |z_eye| as Mesa does.
    if let (Some(off), Some(src)) = (l.fog, setup.fog_source) {
        for (i, v) in range.clone().enumerate() {
            rows[i * l.stride + off] = match src {
                FogCoordSource::FogCoordinate => input.fog_coord[v],
                FogCoordSource::FragmentDepth => p_eye[i].z.abs(),
            };
        }
    }

    // Point size attenuation (GL 1.4, section 3.3): 1 / sqrt(a + b d + c d²) with d = |z_eye|.
    // As Mesa's fixed-function program (an RSQ, of the absolute value): a zero denominator
    // gives an infinite factor and a NaN one NaN; the size clamp in raster.rs takes both.
    if let (Some(off), Some([a, b, c])) = (l.point_size, setup.point_attenuation) {
        for i in 0..n {
            let d = p_eye[i].z.abs();
            let q = a + b * d + c * d * d;
            rows[i * l.stride + off] = 1.0 / q.abs().sqrt();
        }
    }
}

pub use raster::render;
