//! The panels of the demo's "hierarchy of realism": one scene (a ringed planet: a tilted torus
//! around a sphere, over a floor) drawn by luz through its Rust API with more of the
//! fixed-function pipeline switched on in each panel, from bare wireframe to textured, lit,
//! shadowed and reflected.
//!
//! In: a panel kind and a size in pixels. Out: the panel's framebuffer as an [`Image`].
//! Invariants: each panel gets a fresh context (RGBA8, 24-bit depth, 8-bit stencil), so no state
//! leaks from one panel into the next; any GL error a panel's commands record is reported as a
//! failure naming the panel, never ignored.
//!
//! Spec sections used: 2.11 (matrices), 2.14 (lighting, flat shading 2.14.7), 3.5.2 (polygon
//! mode), 3.5.5 (polygon offset), 3.8 (textures, GL_MODULATE), 3.9 (separate specular colour
//! sum), 4.1.5 (stencil), 4.1.8 (blending).

use crate::image::Image;
use crate::mesh::Mesh;
use luz::enable::Cap;
use luz::state::raster::{FrontFace, PolygonMode, ShadeModel};
use luz::state::transform::MatrixMode;
use luz::{ColorFormat, Context, ContextConfig, GlError, GlResult, Mat4, Vec4};
use luz_core::{gl, CompareFunc, Face};
use luz_fragment::{BlendFactor, ClearMask, StencilOp};
use luz_vertex::{LightModelParam, LightParam, MaterialParam};

/// The panels, in the order the sheet shows them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PanelKind {
    Wireframe,
    HiddenLine,
    Flat,
    Smooth,
    Specular,
    Shadow,
    Textured,
    Reflection,
}

impl PanelKind {
    pub const ALL: [PanelKind; 8] = [
        PanelKind::Wireframe,
        PanelKind::HiddenLine,
        PanelKind::Flat,
        PanelKind::Smooth,
        PanelKind::Specular,
        PanelKind::Shadow,
        PanelKind::Textured,
        PanelKind::Reflection,
    ];

    pub fn framing(self) -> Framing {
        match self {
            PanelKind::Shadow | PanelKind::Textured | PanelKind::Reflection => Framing::Wide,
            _ => Framing::Close,
        }
    }

    /// The label under the panel.
    pub fn name(self) -> &'static str {
        match self {
            PanelKind::Wireframe => "WIREFRAME",
            PanelKind::HiddenLine => "HIDDEN LINES REMOVED",
            PanelKind::Flat => "FLAT SHADING",
            PanelKind::Smooth => "SMOOTH (GOURAUD) SHADING",
            PanelKind::Specular => "SPECULAR HIGHLIGHTS",
            PanelKind::Shadow => "PLANAR SHADOW",
            PanelKind::Textured => "TEXTURES UNDER LIGHTING",
            PanelKind::Reflection => "PLANAR REFLECTION",
        }
    }

    /// The GL state that makes the panel, in small print under its name.
    pub fn detail(self) -> &'static str {
        match self {
            PanelKind::Wireframe => "GL_LINE POLYGON MODE, NO DEPTH TEST",
            PanelKind::HiddenLine => "DEPTH-ONLY FILL + POLYGON OFFSET, THEN LINES",
            PanelKind::Flat => "GL_FLAT, ONE DIRECTIONAL LIGHT",
            PanelKind::Smooth => "GL_SMOOTH: COLOURS INTERPOLATED PER VERTEX",
            PanelKind::Specular => "SHININESS 48, TWO LIGHTS, LOCAL VIEWER",
            PanelKind::Shadow => "SHADOW MATRIX, STENCIL ONCE PER PIXEL, BLEND",
            PanelKind::Textured => "CHECKERS: GL_MODULATE + SEPARATE SPECULAR",
            PanelKind::Reflection => "MIRRORED SCENE THROUGH STENCIL, BLENDED FLOOR",
        }
    }
}

/// The meshes every panel draws.
pub struct Scene {
    pub torus: Mesh,
    pub sphere: Mesh,
    pub floor: Mesh,
}

/// The floor's height in world space.
pub const FLOOR_Y: f32 = -1.45;

impl Scene {
    pub fn new() -> Scene {
        Scene {
            torus: Mesh::torus(1.05, 0.3, 40, 16, [5.0, 1.0]),
            sphere: Mesh::sphere(0.55, 24, 12, [2.0, 1.0]),
            floor: Mesh::floor(FLOOR_Y, 4.0, 24, 3.0),
        }
    }
}

const TORUS_COLOR: [f32; 4] = [0.92, 0.55, 0.16, 1.0];
const SPHERE_COLOR: [f32; 4] = [0.22, 0.46, 0.95, 1.0];
const FLOOR_COLOR: [f32; 4] = [0.6, 0.62, 0.67, 1.0];
const WHITE: [f32; 4] = [1.0, 1.0, 1.0, 1.0];

/// The shadow's colour and opacity.
pub const SHADOW_COLOR: [f32; 4] = [0.02, 0.02, 0.05, 0.62];

/// The key light: directional, from the upper left front (world space, w = 0).
const KEY_DIR: [f32; 4] = [-0.55, 1.0, 0.75, 0.0];
/// The light that casts the shadow and the highlights of the last panels (world space).
pub const LAMP_POS: [f32; 4] = [-1.6, 3.6, 1.4, 1.0];

/// A context with a `size` x `size` drawable: RGBA8, 24-bit depth, 8-bit stencil.
fn panel_context(size: u32) -> GlResult<Context> {
    let mut ctx = Context::new(
        ContextConfig { color: ColorFormat::Rgba8, depth_bits: 24, stencil_bits: 8, accum_bits: 0, double_buffered: false },
        None,
    );
    ctx.bind_drawable(size, size)?;
    Ok(ctx)
}

/// The framebuffer's colours as an image.
fn read_back(ctx: &Context, size: u32) -> GlResult<Image> {
    let fb = ctx.framebuffer().ok_or(GlError::InvalidOperation)?;
    let rgba = luz_fragment::read_rgba(&fb, 0, 0, size as i32, size as i32)?;
    Ok(Image::from_rgba_bottom_up(size, size, &rgba))
}

/// A panel with the background alone (what every panel's empty pixels are).
pub fn render_background(size: u32) -> Result<Image, String> {
    let fail = |e: GlError| format!("background: GL error {e:?}");
    let mut ctx = panel_context(size).map_err(fail)?;
    background(&mut ctx).map_err(fail)?;
    read_back(&ctx, size).map_err(fail)
}

/// Renders one panel of `size` x `size` pixels.
pub fn render_panel(scene: &Scene, kind: PanelKind, size: u32) -> Result<Image, String> {
    render_panel_with(scene, kind, size, true)
}

/// [`render_panel`], leaving the planar shadow out unless `shadows` (for the tests, which
/// compare the two).
pub(crate) fn render_panel_with(scene: &Scene, kind: PanelKind, size: u32, shadows: bool) -> Result<Image, String> {
    let fail = |e: GlError| format!("panel {}: GL error {:?}", kind.name(), e);
    let mut ctx = panel_context(size).map_err(fail)?;
    background(&mut ctx).map_err(fail)?;
    camera(&mut ctx, kind.framing()).map_err(fail)?;
    let r = match kind {
        PanelKind::Wireframe => wireframe(&mut ctx, scene),
        PanelKind::HiddenLine => hidden_line(&mut ctx, scene),
        PanelKind::Flat => shaded(&mut ctx, scene, ShadeModel::Flat),
        PanelKind::Smooth => shaded(&mut ctx, scene, ShadeModel::Smooth),
        PanelKind::Specular => specular(&mut ctx, scene),
        PanelKind::Shadow => shadow(&mut ctx, scene, false, shadows),
        PanelKind::Textured => shadow(&mut ctx, scene, true, shadows),
        PanelKind::Reflection => reflection(&mut ctx, scene),
    };
    r.map_err(fail)?;
    if let Some(e) = ctx.take_error() {
        return Err(fail(e));
    }
    read_back(&ctx, size).map_err(fail)
}

/// Clears every buffer and paints a vertical gradient behind the scene.
fn background(ctx: &mut Context) -> GlResult {
    ctx.clear_color(Vec4::new(0.0, 0.0, 0.0, 1.0))?;
    ctx.clear(ClearMask { color: true, depth: true, stencil: true, accum: false })?;
    ctx.matrix_mode(MatrixMode::Projection)?;
    ctx.load_identity()?;
    ctx.matrix_mode(MatrixMode::Modelview)?;
    ctx.load_identity()?;
    ctx.begin(luz::state::raster::PrimitiveMode::Quads)?;
    ctx.color(Vec4::new(0.035, 0.04, 0.055, 1.0))?;
    ctx.vertex(Vec4::new(-1.0, -1.0, 0.0, 1.0))?;
    ctx.vertex(Vec4::new(1.0, -1.0, 0.0, 1.0))?;
    ctx.color(Vec4::new(0.17, 0.19, 0.25, 1.0))?;
    ctx.vertex(Vec4::new(1.0, 1.0, 0.0, 1.0))?;
    ctx.vertex(Vec4::new(-1.0, 1.0, 0.0, 1.0))?;
    ctx.end()
}

/// How far back the camera stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Framing {
    /// The objects fill the panel.
    Close,
    /// Back and higher, so the floor and what lies on it show.
    Wide,
}

/// The perspective projection (glFrustum, section 2.11.2), the same for every panel.
pub fn clip_from_eye() -> Mat4 {
    Mat4::frustum(-0.42, 0.42, -0.42, 0.42, 1.5, 30.0)
}

/// The view: the camera looking slightly down at the origin.
pub fn eye_from_world(framing: Framing) -> Mat4 {
    let (distance, lift, tilt) = match framing {
        Framing::Close => (6.2, -0.05, 24.0),
        Framing::Wide => (9.4, 0.65, 30.0),
    };
    Mat4::translate(0.0, lift, -distance).mul(&Mat4::rotate(tilt, 1.0, 0.0, 0.0)).mul(&Mat4::rotate(-28.0, 0.0, 1.0, 0.0))
}

/// Loads the projection and leaves the modelview matrix as [`eye_from_world`].
fn camera(ctx: &mut Context, framing: Framing) -> GlResult {
    ctx.matrix_mode(MatrixMode::Projection)?;
    ctx.load_matrix(clip_from_eye())?;
    ctx.matrix_mode(MatrixMode::Modelview)?;
    ctx.load_matrix(eye_from_world(framing))
}

/// world_from_torus: the ring tilted like a planet's.
fn torus_model() -> Mat4 {
    Mat4::rotate(-18.0, 0.0, 0.0, 1.0).mul(&Mat4::rotate(-8.0, 1.0, 0.0, 0.0))
}

/// Draws the torus and the sphere under the current modelview matrix (world space), each
/// with its material set by `material` (given the object's base colour).
fn draw_objects(
    ctx: &mut Context,
    scene: &Scene,
    tex: bool,
    material: &mut dyn FnMut(&mut Context, [f32; 4]) -> GlResult,
) -> GlResult {
    material(ctx, SPHERE_COLOR)?;
    scene.sphere.draw(ctx, tex)?;
    ctx.push_matrix()?;
    ctx.mult_matrix(torus_model())?;
    material(ctx, TORUS_COLOR)?;
    scene.torus.draw(ctx, tex)?;
    ctx.pop_matrix()
}

/// Unlit colour only (the wireframe panels).
fn flat_color(ctx: &mut Context, c: [f32; 4]) -> GlResult {
    ctx.color(Vec4::new(c[0], c[1], c[2], 1.0))
}

/// Ambient and diffuse from the base colour, no highlight.
fn matte(ctx: &mut Context, c: [f32; 4]) -> GlResult {
    ctx.material(Face::FrontAndBack, MaterialParam::AmbientAndDiffuse, &c)?;
    ctx.material(Face::FrontAndBack, MaterialParam::Specular, &[0.0, 0.0, 0.0, 1.0])
}

/// The base colour with a white highlight.
fn shiny(ctx: &mut Context, c: [f32; 4]) -> GlResult {
    ctx.material(Face::FrontAndBack, MaterialParam::AmbientAndDiffuse, &c)?;
    ctx.material(Face::FrontAndBack, MaterialParam::Specular, &[0.9, 0.9, 0.9, 1.0])?;
    ctx.material(Face::FrontAndBack, MaterialParam::Shininess, &[48.0])
}

/// Panel 1: every edge, front and back (section 3.5.2, GL_LINE), no depth test.
fn wireframe(ctx: &mut Context, scene: &Scene) -> GlResult {
    ctx.polygon_mode(Face::FrontAndBack, PolygonMode::Line)?;
    draw_objects(ctx, scene, false, &mut |c, col| flat_color(c, lighten(col)))
}

/// Panel 2: the two-pass hidden-line trick. The filled surfaces go into the depth buffer only,
/// pushed back by polygon offset (section 3.5.5) so the lines of visible faces win the depth
/// test against their own faces; then the lines.
fn hidden_line(ctx: &mut Context, scene: &Scene) -> GlResult {
    ctx.set_enabled(Cap::DepthTest, true)?;
    ctx.color_mask([false; 4])?;
    ctx.set_enabled(Cap::PolygonOffsetFill, true)?;
    ctx.polygon_offset(1.0, 1.0)?;
    draw_objects(ctx, scene, false, &mut flat_color)?;
    ctx.set_enabled(Cap::PolygonOffsetFill, false)?;
    ctx.color_mask([true; 4])?;
    ctx.depth_mask(false)?;
    ctx.polygon_mode(Face::FrontAndBack, PolygonMode::Line)?;
    draw_objects(ctx, scene, false, &mut |c, col| flat_color(c, lighten(col)))
}

/// A colour halfway to white (line art reads better light on dark).
fn lighten(c: [f32; 4]) -> [f32; 4] {
    [0.5 + 0.5 * c[0], 0.5 + 0.5 * c[1], 0.5 + 0.5 * c[2], 1.0]
}

/// The key light as light 0, with depth test and lighting on.
fn key_light(ctx: &mut Context) -> GlResult {
    ctx.set_enabled(Cap::DepthTest, true)?;
    ctx.set_enabled(Cap::Lighting, true)?;
    ctx.set_enabled(Cap::Light(0), true)?;
    ctx.light_model(LightModelParam::Ambient, &[0.16, 0.16, 0.2, 1.0])?;
    ctx.light(0, LightParam::Position, &KEY_DIR)?;
    ctx.light(0, LightParam::Diffuse, &[0.95, 0.93, 0.88, 1.0])?;
    ctx.light(0, LightParam::Specular, &WHITE)
}

/// Panels 3 and 4: one directional light, matte materials, flat or smooth shading.
fn shaded(ctx: &mut Context, scene: &Scene, model: ShadeModel) -> GlResult {
    ctx.shade_model(model)?;
    key_light(ctx)?;
    draw_objects(ctx, scene, false, &mut matte)
}

/// A cool fill light from the back right as light 1 (specular too).
fn fill_light(ctx: &mut Context) -> GlResult {
    ctx.set_enabled(Cap::Light(1), true)?;
    ctx.light(1, LightParam::Position, &[1.4, 0.6, -1.0, 0.0])?;
    ctx.light(1, LightParam::Diffuse, &[0.22, 0.26, 0.38, 1.0])?;
    ctx.light(1, LightParam::Specular, &[0.55, 0.65, 0.9, 1.0])
}

/// Panel 5: shininess, two lights and the local viewer (section 2.14.1's V from the vertex).
fn specular(ctx: &mut Context, scene: &Scene) -> GlResult {
    key_light(ctx)?;
    fill_light(ctx)?;
    ctx.light_model(LightModelParam::LocalViewer, &[1.0])?;
    draw_objects(ctx, scene, false, &mut shiny)
}

/// The matrix that projects points from the light at `l` (homogeneous; w = 0 for a direction)
/// onto the plane `p` (a, b, c, d with ax + by + cz + d = 0): M = (p·l) I − l pᵀ, so that
/// M x = (p·l) x − (p·x) l, the point where the ray from l through x meets the plane.
pub fn shadow_matrix(p: [f32; 4], l: [f32; 4]) -> Mat4 {
    let dot: f32 = (0..4).map(|i| p[i] * l[i]).sum();
    let mut m = Mat4::IDENTITY;
    for r in 0..4 {
        for c in 0..4 {
            let id = if r == c { dot } else { 0.0 };
            m.set(r, c, id - l[r] * p[c]);
        }
    }
    m
}

/// The lamp as light 0 (positional, gently attenuated) with the key light's colours.
fn lamp(ctx: &mut Context) -> GlResult {
    key_light(ctx)?;
    ctx.light(0, LightParam::Position, &LAMP_POS)?;
    ctx.light(0, LightParam::LinearAttenuation, &[0.03])?;
    fill_light(ctx)?;
    ctx.light_model(LightModelParam::LocalViewer, &[1.0])
}

/// The floor: matte, lit, textured with `tex`.
fn draw_floor(ctx: &mut Context, scene: &Scene, tex: bool) -> GlResult {
    matte(ctx, FLOOR_COLOR)?;
    scene.floor.draw(ctx, tex)
}

/// Panels 6 and 7: the floor marks the stencil buffer with 1; the objects, squashed onto the
/// floor by [`shadow_matrix`], darken each marked pixel once (the stencil op zeroes it, so
/// overlapping shadow polygons never blend twice) and only on the floor; then the objects.
/// With `textured`, a checkerboard modulates the lit colour and the specular colour is added
/// after texturing (GL_SEPARATE_SPECULAR_COLOR) so the highlights stay white.
fn shadow(ctx: &mut Context, scene: &Scene, textured: bool, shadows: bool) -> GlResult {
    lamp(ctx)?;
    if textured {
        crate::texture::checkerboard(ctx)?;
        ctx.light_model(LightModelParam::ColorControl, &[gl::SEPARATE_SPECULAR_COLOR as f32])?;
        ctx.set_enabled(Cap::Texture(luz_texture::TextureTarget::Texture2D), true)?;
    }
    ctx.set_enabled(Cap::StencilTest, true)?;
    ctx.stencil_func(CompareFunc::Always, 1, !0)?;
    ctx.stencil_op(StencilOp::Keep, StencilOp::Keep, StencilOp::Replace)?;
    draw_floor(ctx, scene, textured)?;
    if shadows {
        draw_shadow(ctx, scene, 1)?;
    }
    ctx.set_enabled(Cap::StencilTest, false)?;
    if textured {
        ctx.set_enabled(Cap::Texture(luz_texture::TextureTarget::Texture2D), true)?;
    }
    draw_objects(ctx, scene, textured, &mut |c, col| shiny(c, if textured { lighten(col) } else { col }))
}

/// The objects' shadow on the pixels whose stencil value is `mark`, which it then clears:
/// unlit, untextured, translucent black, pulled toward the eye by polygon offset so it wins
/// against the floor it lies on. Leaves lighting on and the stencil test off.
fn draw_shadow(ctx: &mut Context, scene: &Scene, mark: i32) -> GlResult {
    ctx.stencil_func(CompareFunc::Equal, mark, !0)?;
    ctx.stencil_op(StencilOp::Keep, StencilOp::Keep, StencilOp::Zero)?;
    ctx.set_enabled(Cap::Lighting, false)?;
    ctx.set_enabled(Cap::Texture(luz_texture::TextureTarget::Texture2D), false)?;
    ctx.set_enabled(Cap::Blend, true)?;
    ctx.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)?;
    ctx.set_enabled(Cap::PolygonOffsetFill, true)?;
    ctx.polygon_offset(-1.0, -2.0)?;
    ctx.push_matrix()?;
    ctx.mult_matrix(shadow_matrix([0.0, 1.0, 0.0, -FLOOR_Y], LAMP_POS))?;
    draw_objects(ctx, scene, false, &mut |c, _| c.color(Vec4::from_array(SHADOW_COLOR)))?;
    ctx.pop_matrix()?;
    ctx.set_enabled(Cap::PolygonOffsetFill, false)?;
    ctx.set_enabled(Cap::Blend, false)?;
    ctx.set_enabled(Cap::Lighting, true)
}

/// Panel 8: a mirror floor. The floor marks the stencil buffer (no colour, no depth); the
/// scene reflected in the plane y = FLOOR_Y (lights reflected too, front faces turned
/// clockwise since the reflection flips handedness) is drawn only there; the floor is blended
/// over it, translucent; then the objects themselves.
fn reflection(ctx: &mut Context, scene: &Scene) -> GlResult {
    ctx.set_enabled(Cap::StencilTest, true)?;
    ctx.stencil_func(CompareFunc::Always, 1, !0)?;
    ctx.stencil_op(StencilOp::Keep, StencilOp::Keep, StencilOp::Replace)?;
    ctx.color_mask([false; 4])?;
    ctx.depth_mask(false)?;
    scene.floor.draw(ctx, false)?;
    ctx.color_mask([true; 4])?;
    ctx.depth_mask(true)?;

    ctx.stencil_func(CompareFunc::Equal, 1, !0)?;
    ctx.stencil_op(StencilOp::Keep, StencilOp::Keep, StencilOp::Keep)?;
    ctx.push_matrix()?;
    ctx.mult_matrix(Mat4::translate(0.0, FLOOR_Y, 0.0))?;
    ctx.mult_matrix(Mat4::scale(1.0, -1.0, 1.0))?;
    ctx.mult_matrix(Mat4::translate(0.0, -FLOOR_Y, 0.0))?;
    ctx.front_face(FrontFace::Cw)?;
    lamp(ctx)?;
    draw_objects(ctx, scene, false, &mut shiny)?;
    ctx.front_face(FrontFace::Ccw)?;
    ctx.pop_matrix()?;
    ctx.set_enabled(Cap::StencilTest, false)?;

    // The lights again in the unreflected world.
    lamp(ctx)?;
    ctx.set_enabled(Cap::Blend, true)?;
    ctx.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, BlendFactor::One, BlendFactor::Zero)?;
    ctx.material(Face::FrontAndBack, MaterialParam::AmbientAndDiffuse, &[0.34, 0.38, 0.48, 0.42])?;
    ctx.material(Face::FrontAndBack, MaterialParam::Specular, &[0.0, 0.0, 0.0, 1.0])?;
    scene.floor.draw(ctx, false)?;
    ctx.set_enabled(Cap::Blend, false)?;
    draw_objects(ctx, scene, false, &mut shiny)
}

#[cfg(test)]
mod tests {
    use super::*;
    use luz::Vec4;

    #[test]
    fn shadow_matrix_projects_along_the_light() {
        // Floor y = -1 (plane 0, 1, 0, 1), point light at (0, 4, 0).
        let m = shadow_matrix([0.0, 1.0, 0.0, 1.0], [0.0, 4.0, 0.0, 1.0]);
        // (1, 0, 0) is 4 below the light and 1 above the floor: the ray from the light
        // through it travels 5 down and 1.25 across, landing at (1.25, -1, 0).
        let q = m.transform(Vec4::new(1.0, 0.0, 0.0, 1.0));
        let q = [q.x / q.w, q.y / q.w, q.z / q.w];
        assert!((q[0] - 1.25).abs() < 1e-6 && (q[1] + 1.0).abs() < 1e-6 && q[2].abs() < 1e-6, "{q:?}");
        // A point already on the floor stays where it is.
        let q = m.transform(Vec4::new(0.5, -1.0, 2.0, 1.0));
        assert!((q.x / q.w - 0.5).abs() < 1e-6 && (q.y / q.w + 1.0).abs() < 1e-6 && (q.z / q.w - 2.0).abs() < 1e-6);
        // A directional light straight down drops points vertically.
        let m = shadow_matrix([0.0, 1.0, 0.0, 1.0], [0.0, 1.0, 0.0, 0.0]);
        let q = m.transform(Vec4::new(0.3, 2.0, -0.7, 1.0));
        assert!((q.x / q.w - 0.3).abs() < 1e-6 && (q.y / q.w + 1.0).abs() < 1e-6 && (q.z / q.w + 0.7).abs() < 1e-6);
    }
}
