//! The current vertex attributes (OpenGL 1.5 section 2.7, state table 6.5): what glColor,
//! glNormal, glTexCoord… set and what each glVertex copies into the vertex it makes; and
//! [`VertexInput`], the vertices a draw collects, as columns.
//!
//! Invariants: values are stored as floats already converted by the rules of table 2.9 (the C
//! boundary converts integer colours to [−1, 1] or [0, 1] before they get here). A [`Column`]
//! holds one value for all vertices while every vertex so far has the same value (bit for
//! bit), and one value per vertex once they differ: the vertex stage reads the same values
//! either way, and the common case (one glColor, then many glVertex) costs no memory per vertex.

use crate::alloc;
use crate::limits::MAX_TEXTURE_UNITS;
use luz_core::{GlResult, Vec3, Vec4};
use std::ops::{Index, Range};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurrentAttribs {
    pub color: Vec4,
    pub secondary_color: Vec4,
    pub normal: Vec3,
    pub tex_coords: [Vec4; MAX_TEXTURE_UNITS],
    pub fog_coord: f32,
    pub edge_flag: bool,
    pub index: f32,
}

impl Default for CurrentAttribs {
    fn default() -> Self {
        CurrentAttribs {
            color: Vec4::ONE,
            secondary_color: Vec4::new(0.0, 0.0, 0.0, 1.0),
            normal: Vec3::new(0.0, 0.0, 1.0),
            tex_coords: [Vec4::new(0.0, 0.0, 0.0, 1.0); MAX_TEXTURE_UNITS],
            fog_coord: 0.0,
            edge_flag: true,
            index: 1.0,
        }
    }
}

/// Equality of the bits, so that a column stays constant only when the values are the same to
/// the last bit (−0 and +0, and NaNs, stay apart).
pub trait SameBits: Copy {
    fn same_bits(&self, other: &Self) -> bool;
}

impl SameBits for f32 {
    fn same_bits(&self, other: &Self) -> bool {
        self.to_bits() == other.to_bits()
    }
}

impl SameBits for bool {
    fn same_bits(&self, other: &Self) -> bool {
        self == other
    }
}

impl SameBits for Vec3 {
    fn same_bits(&self, o: &Self) -> bool {
        self.x.same_bits(&o.x) && self.y.same_bits(&o.y) && self.z.same_bits(&o.z)
    }
}

impl SameBits for Vec4 {
    fn same_bits(&self, o: &Self) -> bool {
        self.x.same_bits(&o.x) && self.y.same_bits(&o.y) && self.z.same_bits(&o.z) && self.w.same_bits(&o.w)
    }
}

/// The capacity a cleared column keeps for the next draw; a larger one is given back, so one
/// huge glBegin/glEnd does not hold its memory for the life of the context.
const KEPT_CAPACITY: usize = 1 << 16;

/// One attribute of the vertices of a draw. Invariant: `values` is empty (every vertex has
/// `constant`) or holds one value per vertex.
#[derive(Clone, Debug, Default)]
pub struct Column<T> {
    constant: T,
    values: Vec<T>,
}

impl<T: SameBits> Column<T> {
    /// Every vertex has `value`.
    pub fn constant(value: T) -> Column<T> {
        Column { constant: value, values: Vec::new() }
    }

    /// One value per vertex (an empty `values` is a column of no vertices).
    pub fn per_vertex(values: Vec<T>) -> Column<T>
    where
        T: Default,
    {
        Column { constant: T::default(), values }
    }

    /// Whether the column holds one value for all vertices.
    pub fn is_constant(&self) -> bool {
        self.values.is_empty()
    }

    /// The per-vertex values, empty while the column is constant.
    pub fn values(&self) -> &[T] {
        &self.values
    }

    /// Makes room for vertex number `n` (0-based) with `value`: a constant column that
    /// `value` differs from becomes `n` copies of the constant. The column's values stay
    /// those of the first `n` vertices; GL_OUT_OF_MEMORY leaves it as it was.
    fn prepare(&mut self, value: &T, n: usize) -> GlResult {
        if !self.values.is_empty() {
            return alloc::reserve(&mut self.values, 1);
        }
        if n == 0 || value.same_bits(&self.constant) {
            return Ok(());
        }
        let mut values = Vec::new();
        alloc::reserve(&mut values, n + 1)?;
        values.resize(n, self.constant);
        self.values = values;
        Ok(())
    }

    /// Appends vertex number `n` after [`Column::prepare`] made room (cannot fail).
    fn push_prepared(&mut self, value: T, n: usize) {
        if !self.values.is_empty() {
            self.values.push(value);
        } else if n == 0 {
            self.constant = value;
        }
    }

    /// The values of vertices `range`: a slice of the column, or `scratch` filled with the
    /// constant.
    pub fn slice<'a>(&'a self, range: Range<usize>, scratch: &'a mut Vec<T>) -> &'a [T] {
        if self.values.is_empty() {
            scratch.clear();
            scratch.resize(range.len(), self.constant);
            scratch
        } else {
            &self.values[range]
        }
    }

    /// The values of the first `n` vertices, one each.
    pub fn to_vec(&self, n: usize) -> Vec<T> {
        if self.values.is_empty() {
            vec![self.constant; n]
        } else {
            self.values[..n].to_vec()
        }
    }

    /// A copy, or GL_OUT_OF_MEMORY.
    pub fn try_clone(&self) -> GlResult<Column<T>> {
        Ok(Column { constant: self.constant, values: alloc::copied(&self.values)? })
    }

    fn clear(&mut self) {
        self.values.clear();
        if self.values.capacity() > KEPT_CAPACITY {
            self.values = Vec::new();
        }
    }
}

impl<T> Index<usize> for Column<T> {
    type Output = T;
    /// The value of vertex `i`.
    fn index(&self, i: usize) -> &T {
        if self.values.is_empty() {
            &self.constant
        } else {
            &self.values[i]
        }
    }
}

/// Vertices in object space with the attributes each one took from the current values or
/// from the arrays: the input of the vertex stage, as columns so the stage runs over batches.
/// Positions always differ from vertex to vertex; the other attributes are [`Column`]s.
#[derive(Clone, Debug, Default)]
pub struct VertexInput {
    pub position: Vec<Vec4>,
    pub normal: Column<Vec3>,
    pub color: Column<Vec4>,
    pub secondary_color: Column<Vec4>,
    pub tex_coords: [Column<Vec4>; MAX_TEXTURE_UNITS],
    pub fog_coord: Column<f32>,
    pub edge_flag: Column<bool>,
}

impl VertexInput {
    pub fn len(&self) -> usize {
        self.position.len()
    }
    pub fn is_empty(&self) -> bool {
        self.position.is_empty()
    }
    /// No vertices; the columns keep a bounded capacity for the next draw.
    pub fn clear(&mut self) {
        self.position.clear();
        if self.position.capacity() > KEPT_CAPACITY {
            self.position = Vec::new();
        }
        self.normal.clear();
        self.color.clear();
        self.secondary_color.clear();
        for t in &mut self.tex_coords {
            t.clear();
        }
        self.fog_coord.clear();
        self.edge_flag.clear();
    }
    /// A copy, or GL_OUT_OF_MEMORY.
    pub fn try_clone(&self) -> GlResult<VertexInput> {
        let mut tex_coords: [Column<Vec4>; MAX_TEXTURE_UNITS] = Default::default();
        for (t, src) in tex_coords.iter_mut().zip(&self.tex_coords) {
            *t = src.try_clone()?;
        }
        Ok(VertexInput {
            position: alloc::copied(&self.position)?,
            normal: self.normal.try_clone()?,
            color: self.color.try_clone()?,
            secondary_color: self.secondary_color.try_clone()?,
            tex_coords,
            fog_coord: self.fog_coord.try_clone()?,
            edge_flag: self.edge_flag.try_clone()?,
        })
    }
    /// Appends one vertex at `p_obj` carrying the current attributes; GL_OUT_OF_MEMORY when
    /// there is no room, and then the vertices are as they were.
    pub fn push(&mut self, p_obj: Vec4, cur: &CurrentAttribs) -> GlResult {
        let n = self.position.len();
        alloc::reserve(&mut self.position, 1)?;
        self.normal.prepare(&cur.normal, n)?;
        self.color.prepare(&cur.color, n)?;
        self.secondary_color.prepare(&cur.secondary_color, n)?;
        for (t, c) in self.tex_coords.iter_mut().zip(cur.tex_coords.iter()) {
            t.prepare(c, n)?;
        }
        self.fog_coord.prepare(&cur.fog_coord, n)?;
        self.edge_flag.prepare(&cur.edge_flag, n)?;
        self.position.push(p_obj);
        self.normal.push_prepared(cur.normal, n);
        self.color.push_prepared(cur.color, n);
        self.secondary_color.push_prepared(cur.secondary_color, n);
        for (t, c) in self.tex_coords.iter_mut().zip(cur.tex_coords.iter()) {
            t.push_prepared(*c, n);
        }
        self.fog_coord.push_prepared(cur.fog_coord, n);
        self.edge_flag.push_prepared(cur.edge_flag, n);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::{process_vertices, DrawCache, DrawSetup, ProcessedVertices};

    /// The reference twin: every attribute of every vertex stored (the layout before columns
    /// could be constant).
    #[derive(Default)]
    struct PlainInput {
        position: Vec<Vec4>,
        normal: Vec<Vec3>,
        color: Vec<Vec4>,
        secondary_color: Vec<Vec4>,
        tex_coords: [Vec<Vec4>; MAX_TEXTURE_UNITS],
        fog_coord: Vec<f32>,
        edge_flag: Vec<bool>,
    }

    impl PlainInput {
        fn push(&mut self, p_obj: Vec4, cur: &CurrentAttribs) {
            self.position.push(p_obj);
            self.normal.push(cur.normal);
            self.color.push(cur.color);
            self.secondary_color.push(cur.secondary_color);
            for (t, c) in self.tex_coords.iter_mut().zip(cur.tex_coords.iter()) {
                t.push(*c);
            }
            self.fog_coord.push(cur.fog_coord);
            self.edge_flag.push(cur.edge_flag);
        }
        fn clear(&mut self) {
            *self = PlainInput::default();
        }
    }

    /// A small deterministic generator (Knuth's 64-bit linear congruence, high bits).
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            self.0 >> 24
        }
        fn below(&mut self, n: u64) -> u64 {
            self.next() % n
        }
        /// A float from a few that differ only in their bits, or a random one.
        fn float(&mut self) -> f32 {
            const ODD: [f32; 6] = [0.0, -0.0, 1.0, 0.5, f32::NAN, f32::INFINITY];
            if self.below(4) == 0 {
                (self.below(1000) as f32) / 250.0 - 2.0
            } else {
                ODD[self.below(ODD.len() as u64) as usize]
            }
        }
        fn vec4(&mut self) -> Vec4 {
            Vec4::new(self.float(), self.float(), self.float(), self.float())
        }
    }

    fn same_column<T: SameBits + std::fmt::Debug>(what: &str, col: &Column<T>, plain: &[T]) {
        for (i, v) in plain.iter().enumerate() {
            assert!(col[i].same_bits(v), "{what} of vertex {i}: {:?} vs {v:?}", col[i]);
        }
        assert_eq!(col.to_vec(plain.len()).len(), plain.len());
    }

    fn same_input(compact: &VertexInput, plain: &PlainInput) {
        assert_eq!(compact.len(), plain.position.len());
        assert_eq!(compact.position.len(), plain.position.len());
        for (a, b) in compact.position.iter().zip(&plain.position) {
            assert!(a.same_bits(b), "position {a:?} vs {b:?}");
        }
        same_column("normal", &compact.normal, &plain.normal);
        same_column("colour", &compact.color, &plain.color);
        same_column("secondary colour", &compact.secondary_color, &plain.secondary_color);
        for u in 0..MAX_TEXTURE_UNITS {
            same_column("texture coordinates", &compact.tex_coords[u], &plain.tex_coords[u]);
        }
        same_column("fog coordinate", &compact.fog_coord, &plain.fog_coord);
        same_column("edge flag", &compact.edge_flag, &plain.edge_flag);
    }

    /// Random sequences of attribute changes and vertices, with the occasional restart.
    fn sweep(seed: u64, steps: usize, mut check: impl FnMut(&VertexInput, &PlainInput)) {
        let mut rng = Rng(seed);
        let mut cur = CurrentAttribs::default();
        let mut compact = VertexInput::default();
        let mut plain = PlainInput::default();
        for _ in 0..steps {
            match rng.below(16) {
                0 => cur.color = rng.vec4(),
                1 => cur.normal = rng.vec4().xyz(),
                2 => cur.secondary_color = rng.vec4(),
                3 => cur.tex_coords[rng.below(MAX_TEXTURE_UNITS as u64) as usize] = rng.vec4(),
                4 => cur.fog_coord = rng.float(),
                5 => cur.edge_flag = rng.below(2) == 0,
                6 if rng.below(8) == 0 => {
                    check(&compact, &plain);
                    compact.clear();
                    plain.clear();
                }
                _ => {
                    let p = Vec4::new(rng.float(), rng.float(), 0.0, 1.0);
                    compact.push(p, &cur).unwrap();
                    plain.push(p, &cur);
                }
            }
        }
        check(&compact, &plain);
    }

    #[test]
    fn constant_columns_hold_the_values_of_the_plain_per_vertex_columns() {
        for seed in 1..200 {
            sweep(seed * 0x9E37_79B9, 400, same_input);
        }
    }

    #[test]
    fn one_colour_for_many_vertices_stores_no_colour_per_vertex() {
        let mut cur = CurrentAttribs::default();
        cur.color = Vec4::new(0.25, 0.5, 0.75, 1.0);
        let mut input = VertexInput::default();
        for i in 0..1000 {
            input.push(Vec4::new(i as f32, 0.0, 0.0, 1.0), &cur).unwrap();
        }
        assert!(input.color.is_constant() && input.normal.is_constant() && input.tex_coords[3].is_constant());
        cur.color.x = -0.0;
        input.push(Vec4::ZERO, &cur).unwrap();
        assert!(!input.color.is_constant());
        assert_eq!(input.color.values().len(), 1001);
        assert_eq!(input.color[999], Vec4::new(0.25, 0.5, 0.75, 1.0));
        assert!(input.color[1000].x.is_sign_negative());
    }

    /// The same input with every column given per vertex.
    fn materialized(input: &VertexInput) -> VertexInput {
        let n = input.len();
        VertexInput {
            position: input.position.clone(),
            normal: Column::per_vertex(input.normal.to_vec(n)),
            color: Column::per_vertex(input.color.to_vec(n)),
            secondary_color: Column::per_vertex(input.secondary_color.to_vec(n)),
            tex_coords: std::array::from_fn(|u| Column::per_vertex(input.tex_coords[u].to_vec(n))),
            fog_coord: Column::per_vertex(input.fog_coord.to_vec(n)),
            edge_flag: Column::per_vertex(input.edge_flag.to_vec(n)),
        }
    }

    #[test]
    fn the_vertex_stage_gives_the_same_rows_from_constant_and_full_columns() {
        use crate::enable::Cap;
        use luz_core::gl;
        let mut c = crate::Context::new(crate::ContextConfig::RGBA8_DEPTH24_STENCIL8, None);
        for token in [gl::LIGHTING, gl::LIGHT0, gl::COLOR_MATERIAL, gl::FOG, gl::TEXTURE_2D, gl::TEXTURE_GEN_S, gl::NORMALIZE] {
            c.set_enabled(Cap::from_gl(token, 0).unwrap(), true).unwrap();
        }
        c.state.fog.source = crate::state::FogCoordSource::FogCoordinate;
        let setup = DrawSetup::new(&c.state, true);
        let mut cache = DrawCache::default();
        for seed in 1..40 {
            // Long enough to cross the vertex stage's batches.
            sweep(seed * 0x51_7CC1, 3000, |compact, _| {
                let mut a = ProcessedVertices::default();
                let mut b = ProcessedVertices::default();
                process_vertices(&setup, compact, &mut cache, &mut a).unwrap();
                process_vertices(&setup, &materialized(compact), &mut cache, &mut b).unwrap();
                let bits = |p: &ProcessedVertices| p.verts.data.iter().map(|x| x.to_bits()).collect::<Vec<u32>>();
                assert_eq!(bits(&a), bits(&b));
                assert_eq!(a.edge, b.edge);
            });
        }
    }
}
