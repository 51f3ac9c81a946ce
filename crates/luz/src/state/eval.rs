//! Evaluator state (OpenGL 1.5 section 5.1, state table 6.26): the control points of the
//! eighteen maps of table 5.1 and the grids of glMapGrid1/glMapGrid2, with the spec's defaults.
//!
//! In: values the evaluator commands (crate::eval) have validated. Out: what glEvalCoord,
//! glEvalMesh and glGetMap read.
//! Invariants: a 1-D map holds `order` control points, a 2-D map `uorder * vorder`, each of
//! [`MapKind::components`] floats, packed with the u index outermost (R_ij starts at
//! `(i * vorder + j) * k`), which is the order glGetMap(GL_COEFF) returns them in; orders are in
//! 1..=[`MAX_EVAL_ORDER`] and u1 != u2, v1 != v2 once a command has set a map (the initial maps
//! have order 1 and the domain [0, 1]). The enables (GL_MAP1_*, GL_MAP2_*, GL_AUTO_NORMAL) are
//! `State::enabled_maps` and `State::auto_normal`. The maps are not part of any attribute
//! group; the grids are in GL_EVAL_BIT.

use luz_core::gl;
use std::sync::Arc;

/// GL_MAX_EVAL_ORDER (Mesa's value).
pub const MAX_EVAL_ORDER: usize = 30;

/// What a map produces (table 5.1): the same nine kinds for one and two dimensions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MapKind {
    Vertex3,
    Vertex4,
    Index,
    Color4,
    Normal,
    TexCoord1,
    TexCoord2,
    TexCoord3,
    TexCoord4,
}

impl MapKind {
    pub const ALL: [MapKind; 9] = [
        MapKind::Vertex3,
        MapKind::Vertex4,
        MapKind::Index,
        MapKind::Color4,
        MapKind::Normal,
        MapKind::TexCoord1,
        MapKind::TexCoord2,
        MapKind::TexCoord3,
        MapKind::TexCoord4,
    ];

    /// k, the number of values of one control point (table 5.1).
    pub fn components(self) -> usize {
        match self {
            MapKind::Index | MapKind::TexCoord1 => 1,
            MapKind::TexCoord2 => 2,
            MapKind::Vertex3 | MapKind::Normal | MapKind::TexCoord3 => 3,
            MapKind::Vertex4 | MapKind::Color4 | MapKind::TexCoord4 => 4,
        }
    }

    /// The slot of this kind in [`EvalState`]'s arrays.
    pub fn slot(self) -> usize {
        self as usize
    }

    /// GL_MAP1_*.
    pub fn map1_token(self) -> u32 {
        match self {
            MapKind::Vertex3 => gl::MAP1_VERTEX_3,
            MapKind::Vertex4 => gl::MAP1_VERTEX_4,
            MapKind::Index => gl::MAP1_INDEX,
            MapKind::Color4 => gl::MAP1_COLOR_4,
            MapKind::Normal => gl::MAP1_NORMAL,
            MapKind::TexCoord1 => gl::MAP1_TEXTURE_COORD_1,
            MapKind::TexCoord2 => gl::MAP1_TEXTURE_COORD_2,
            MapKind::TexCoord3 => gl::MAP1_TEXTURE_COORD_3,
            MapKind::TexCoord4 => gl::MAP1_TEXTURE_COORD_4,
        }
    }

    /// GL_MAP2_*.
    pub fn map2_token(self) -> u32 {
        match self {
            MapKind::Vertex3 => gl::MAP2_VERTEX_3,
            MapKind::Vertex4 => gl::MAP2_VERTEX_4,
            MapKind::Index => gl::MAP2_INDEX,
            MapKind::Color4 => gl::MAP2_COLOR_4,
            MapKind::Normal => gl::MAP2_NORMAL,
            MapKind::TexCoord1 => gl::MAP2_TEXTURE_COORD_1,
            MapKind::TexCoord2 => gl::MAP2_TEXTURE_COORD_2,
            MapKind::TexCoord3 => gl::MAP2_TEXTURE_COORD_3,
            MapKind::TexCoord4 => gl::MAP2_TEXTURE_COORD_4,
        }
    }

    /// The initial control point of both maps of this kind (table 6.26): the defaults of the
    /// current values, index 1.
    fn initial_point(self) -> &'static [f32] {
        const POSITION: [f32; 4] = [0.0, 0.0, 0.0, 1.0];
        match self {
            MapKind::Vertex3 => &POSITION[..3],
            MapKind::Vertex4 => &POSITION,
            MapKind::Index => &[1.0],
            MapKind::Color4 => &[1.0, 1.0, 1.0, 1.0],
            MapKind::Normal => &[0.0, 0.0, 1.0],
            MapKind::TexCoord1 => &POSITION[..1],
            MapKind::TexCoord2 => &POSITION[..2],
            MapKind::TexCoord3 => &POSITION[..3],
            MapKind::TexCoord4 => &POSITION,
        }
    }
}

/// A target of glMap1, glMap2 and glGetMap.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MapTarget {
    Map1(MapKind),
    Map2(MapKind),
}

impl MapTarget {
    /// Decodes GL_MAP1_* / GL_MAP2_*.
    pub fn from_gl(e: u32) -> Option<MapTarget> {
        MapKind::ALL.into_iter().find_map(|k| {
            if k.map1_token() == e {
                Some(MapTarget::Map1(k))
            } else if k.map2_token() == e {
                Some(MapTarget::Map2(k))
            } else {
                None
            }
        })
    }
}

/// A one-dimensional map: `order` control points over the domain [u1, u2].
#[derive(Clone, Debug, PartialEq)]
pub struct Map1 {
    pub order: usize,
    pub u1: f32,
    pub u2: f32,
    /// Shared so that the attribute stack's copies of the state cost nothing.
    pub points: Arc<[f32]>,
}

/// A two-dimensional map: `uorder * vorder` control points over [u1, u2] x [v1, v2].
#[derive(Clone, Debug, PartialEq)]
pub struct Map2 {
    pub uorder: usize,
    pub vorder: usize,
    pub u1: f32,
    pub u2: f32,
    pub v1: f32,
    pub v2: f32,
    pub points: Arc<[f32]>,
}

/// glMapGrid1: `n` partitions of [u1, u2].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid1 {
    pub n: i32,
    pub u1: f32,
    pub u2: f32,
}

/// glMapGrid2: `un` partitions of [u1, u2] and `vn` of [v1, v2].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid2 {
    pub un: i32,
    pub u1: f32,
    pub u2: f32,
    pub vn: i32,
    pub v1: f32,
    pub v2: f32,
}

impl Grid1 {
    /// Δu = (u2 − u1)/n (section 5.1).
    pub fn du(&self) -> f32 {
        (self.u2 - self.u1) / self.n as f32
    }
}

impl Grid2 {
    /// Δu = (u2 − u1)/n (section 5.1).
    pub fn du(&self) -> f32 {
        (self.u2 - self.u1) / self.un as f32
    }
    /// Δv = (v2 − v1)/m (section 5.1).
    pub fn dv(&self) -> f32 {
        (self.v2 - self.v1) / self.vn as f32
    }
}

/// The maps and grids of a context.
#[derive(Clone, Debug, PartialEq)]
pub struct EvalState {
    pub map1: [Map1; 9],
    pub map2: [Map2; 9],
    pub grid1: Grid1,
    pub grid2: Grid2,
}

impl Default for EvalState {
    fn default() -> Self {
        EvalState {
            map1: MapKind::ALL.map(|k| Map1 { order: 1, u1: 0.0, u2: 1.0, points: k.initial_point().into() }),
            map2: MapKind::ALL.map(|k| Map2 {
                uorder: 1,
                vorder: 1,
                u1: 0.0,
                u2: 1.0,
                v1: 0.0,
                v2: 1.0,
                points: k.initial_point().into(),
            }),
            grid1: Grid1 { n: 1, u1: 0.0, u2: 1.0 },
            grid2: Grid2 { un: 1, u1: 0.0, u2: 1.0, vn: 1, v1: 0.0, v2: 1.0 },
        }
    }
}

impl EvalState {
    pub fn map1(&self, k: MapKind) -> &Map1 {
        &self.map1[k.slot()]
    }
    pub fn map2(&self, k: MapKind) -> &Map2 {
        &self.map2[k.slot()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_follow_table_6_26() {
        let e = EvalState::default();
        for k in MapKind::ALL {
            assert_eq!(e.map1(k).points.len(), k.components());
            assert_eq!(e.map2(k).points.len(), k.components());
            assert_eq!((e.map1(k).order, e.map1(k).u1, e.map1(k).u2), (1, 0.0, 1.0));
            let m = e.map2(k);
            assert_eq!((m.uorder, m.vorder, m.u1, m.u2, m.v1, m.v2), (1, 1, 0.0, 1.0, 0.0, 1.0));
        }
        assert_eq!(&*e.map1(MapKind::Color4).points, &[1.0; 4]);
        assert_eq!(&*e.map2(MapKind::Normal).points, &[0.0, 0.0, 1.0]);
        assert_eq!(&*e.map1(MapKind::Index).points, &[1.0]);
        assert_eq!(&*e.map2(MapKind::Vertex4).points, &[0.0, 0.0, 0.0, 1.0]);
        assert_eq!(e.grid1, Grid1 { n: 1, u1: 0.0, u2: 1.0 });
        assert_eq!((e.grid2.un, e.grid2.vn), (1, 1));
    }

    #[test]
    fn targets_decode_both_dimensions() {
        assert_eq!(MapTarget::from_gl(gl::MAP1_VERTEX_3), Some(MapTarget::Map1(MapKind::Vertex3)));
        assert_eq!(MapTarget::from_gl(gl::MAP2_TEXTURE_COORD_4), Some(MapTarget::Map2(MapKind::TexCoord4)));
        assert_eq!(MapTarget::from_gl(gl::TEXTURE_2D), None);
        for k in MapKind::ALL {
            assert_eq!(MapTarget::from_gl(k.map1_token()), Some(MapTarget::Map1(k)));
            assert_eq!(MapTarget::from_gl(k.map2_token()), Some(MapTarget::Map2(k)));
        }
    }

    #[test]
    fn grid_steps() {
        let g = Grid2 { un: 4, u1: 1.0, u2: 3.0, vn: 8, v1: 2.0, v2: 0.0 };
        assert_eq!((g.du(), g.dv()), (0.5, -0.25));
        assert_eq!(Grid1 { n: 10, u1: 0.0, u2: 5.0 }.du(), 0.5);
    }
}
