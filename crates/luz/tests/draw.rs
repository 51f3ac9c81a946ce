//! End-to-end checks of the engine through its Rust API: state in, pixels out.

use luz::enable::Cap;
use luz::state::raster::{PolygonMode, PrimitiveMode, ShadeModel};
use luz::{ColorFormat, Context, ContextConfig, Mat4, Vec3, Vec4};
use luz_core::{CompareFunc, Face, GlError};
use luz_fragment::{BlendFactor, ClearMask};

fn context(w: u32, h: u32) -> Context {
    let mut c = Context::new(
        ContextConfig { color: ColorFormat::Rgba8, depth_bits: 24, stencil_bits: 8, accum_bits: 0, double_buffered: false },
        None,
    );
    c.bind_drawable(w, h).unwrap();
    c
}

fn pixels(c: &Context) -> Vec<[f32; 4]> {
    let fb = c.framebuffer().unwrap();
    luz_fragment::read_rgba(&fb, 0, 0, fb.width as i32, fb.height as i32).unwrap()
}

fn clear_color(c: &mut Context) {
    c.clear(ClearMask { color: true, depth: true, stencil: true, accum: false }).unwrap();
}

fn tri(c: &mut Context, v: [[f32; 2]; 3]) {
    c.begin(PrimitiveMode::Triangles).unwrap();
    for p in v {
        c.vertex(Vec4::new(p[0], p[1], 0.0, 1.0)).unwrap();
    }
    c.end().unwrap();
}

/// Additive blending of 1/255 per fragment counts how often each pixel is drawn.
fn coverage_counts(c: &mut Context) -> Vec<u32> {
    pixels(c).iter().map(|p| (p[0] * 255.0).round() as u32).collect()
}

#[test]
fn a_mesh_of_triangles_covers_each_pixel_exactly_once() {
    let mut c = context(64, 64);
    clear_color(&mut c);
    c.set_enabled(Cap::Blend, true).unwrap();
    c.blend_func(BlendFactor::One, BlendFactor::One, BlendFactor::One, BlendFactor::One).unwrap();
    c.color(Vec4::new(1.0 / 255.0, 0.0, 0.0, 1.0)).unwrap();
    // A fan of triangles around an off-centre point, covering the whole window in NDC.
    let centre = [0.137f32, -0.291];
    let ring = [[-1.0f32, -1.0], [0.3, -1.0], [1.0, -1.0], [1.0, 0.45], [1.0, 1.0], [-0.2, 1.0], [-1.0, 1.0], [-1.0, 0.1]];
    for i in 0..ring.len() {
        tri(&mut c, [centre, ring[i], ring[(i + 1) % ring.len()]]);
    }
    let counts = coverage_counts(&mut c);
    assert!(counts.iter().all(|&n| n == 1), "counts other than 1: {:?}", counts.iter().filter(|&&n| n != 1).count());
}

#[test]
fn flat_shading_takes_the_provoking_vertex_colour() {
    let mut c = context(16, 16);
    clear_color(&mut c);
    c.shade_model(ShadeModel::Flat).unwrap();
    c.begin(PrimitiveMode::Triangles).unwrap();
    c.color(Vec4::new(1.0, 0.0, 0.0, 1.0)).unwrap();
    c.vertex(Vec4::new(-1.0, -1.0, 0.0, 1.0)).unwrap();
    c.color(Vec4::new(0.0, 1.0, 0.0, 1.0)).unwrap();
    c.vertex(Vec4::new(1.0, -1.0, 0.0, 1.0)).unwrap();
    c.color(Vec4::new(0.0, 0.0, 1.0, 1.0)).unwrap();
    c.vertex(Vec4::new(-1.0, 1.0, 0.0, 1.0)).unwrap();
    c.end().unwrap();
    let p = pixels(&c);
    assert_eq!(p[16 * 2 + 2], [0.0, 0.0, 1.0, 1.0]);
}

#[test]
fn a_directional_light_gives_the_lambert_term() {
    // Default light 0: white, from +z; default material diffuse 0.8, ambient 0.2 with the default
    // global ambient 0.2: colour = 0.2*0.2 + 0.8*cos(angle) with the normal tilted 60 degrees.
    let mut c = context(8, 8);
    clear_color(&mut c);
    c.set_enabled(Cap::Lighting, true).unwrap();
    c.set_enabled(Cap::Light(0), true).unwrap();
    let n = Vec3::new((60f32).to_radians().sin(), 0.0, (60f32).to_radians().cos());
    c.normal(n).unwrap();
    tri(&mut c, [[-1.0, -1.0], [3.0, -1.0], [-1.0, 3.0]]);
    let p = pixels(&c)[0];
    let expected = 0.04 + 0.8 * 0.5;
    assert!((p[0] - expected).abs() <= 0.5 / 255.0 + 1e-6, "{p:?} vs {expected}");
    assert_eq!(p[3], 1.0);
}

#[test]
fn depth_test_keeps_the_nearer_surface_whatever_the_order() {
    let mut c = context(8, 8);
    clear_color(&mut c);
    c.set_enabled(Cap::DepthTest, true).unwrap();
    c.depth_func(CompareFunc::Less).unwrap();
    for (z, col) in [(0.5f32, [1.0, 0.0, 0.0]), (-0.5, [0.0, 1.0, 0.0]), (0.2, [0.0, 0.0, 1.0])] {
        c.color(Vec4::new(col[0], col[1], col[2], 1.0)).unwrap();
        c.begin(PrimitiveMode::Quads).unwrap();
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            c.vertex(Vec4::new(x, y, z, 1.0)).unwrap();
        }
        c.end().unwrap();
    }
    assert_eq!(pixels(&c)[27], [0.0, 1.0, 0.0, 1.0]);
}

#[test]
fn culling_and_polygon_mode_follow_the_facing_in_window_space() {
    let mut c = context(16, 16);
    clear_color(&mut c);
    c.set_enabled(Cap::CullFace, true).unwrap();
    c.cull_face(Face::Back).unwrap();
    // Clockwise in window space: a back face, culled.
    tri(&mut c, [[-1.0, -1.0], [-1.0, 1.0], [1.0, -1.0]]);
    assert!(pixels(&c).iter().all(|p| p[0] == 0.0));
    c.set_enabled(Cap::CullFace, false).unwrap();
    c.polygon_mode(Face::Back, PolygonMode::Line).unwrap();
    tri(&mut c, [[-0.8, -0.8], [-0.8, 0.8], [0.8, -0.8]]);
    let lit = pixels(&c).iter().filter(|p| p[0] > 0.0).count();
    // Three edges of about 13 pixels each, sharing corners; a fill would be about 80 pixels.
    assert!((30..=45).contains(&lit), "an outline, not a fill: {lit}");
}

#[test]
fn user_clip_plane_cuts_in_eye_space() {
    let mut c = context(16, 16);
    clear_color(&mut c);
    // Keep x >= 0 in eye space; the modelview at glClipPlane time is a translation by -0.5, so
    // the plane x - 0 >= 0 in object space becomes x_eye >= -0.5.
    c.mult_matrix(Mat4::translate(-0.5, 0.0, 0.0)).unwrap();
    c.clip_plane(0, [1.0, 0.0, 0.0, 0.0]).unwrap();
    c.load_identity().unwrap();
    c.set_enabled(Cap::ClipPlane(0), true).unwrap();
    tri(&mut c, [[-1.0, -1.0], [3.0, -1.0], [-1.0, 3.0]]);
    let p = pixels(&c);
    // x_ndc >= -0.5 is pixel column 4 onwards of 16.
    assert_eq!(p[8 * 16 + 3][0], 0.0);
    assert_eq!(p[8 * 16 + 4][0], 1.0);
}

#[test]
fn errors_leave_state_unchanged_and_the_first_one_sticks() {
    let mut c = context(4, 4);
    assert_eq!(c.line_width(-1.0), Err(GlError::InvalidValue));
    assert_eq!(c.state.raster.line_width, 1.0);
    c.begin(PrimitiveMode::Points).unwrap();
    assert_eq!(c.matrix_mode(luz::state::transform::MatrixMode::Projection), Err(GlError::InvalidOperation));
    assert_eq!(c.begin(PrimitiveMode::Points), Err(GlError::InvalidOperation));
    c.end().unwrap();
    c.record_error(GlError::InvalidEnum);
    c.record_error(GlError::InvalidValue);
    assert_eq!(c.take_error(), Some(GlError::InvalidEnum));
    assert_eq!(c.take_error(), None);
}

#[test]
fn display_lists_replay_what_was_compiled() {
    let mut c = context(8, 8);
    clear_color(&mut c);
    let list = c.gen_lists(1).unwrap();
    c.new_list(list, luz::list::ListMode::Compile).unwrap();
    c.submit(|c| c.color(Vec4::new(0.0, 1.0, 0.0, 1.0)));
    c.submit(|c| c.rect(-1.0, -1.0, 1.0, 1.0));
    c.end_list().unwrap();
    // Compiling drew nothing and left the current colour alone.
    assert_eq!(pixels(&c)[0], [0.0, 0.0, 0.0, 0.0]);
    assert_eq!(c.state.current.color, Vec4::ONE);
    c.call_list(list).unwrap();
    assert_eq!(pixels(&c)[0], [0.0, 1.0, 0.0, 1.0]);
}

/// A scene big enough to be rasterized in parallel bands: lit, depth-tested, blended spheres.
fn busy_scene(c: &mut Context) {
    clear_color(c);
    c.set_enabled(Cap::DepthTest, true).unwrap();
    c.set_enabled(Cap::Lighting, true).unwrap();
    c.set_enabled(Cap::Light(0), true).unwrap();
    c.set_enabled(Cap::Blend, true).unwrap();
    c.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, BlendFactor::One, BlendFactor::Zero).unwrap();
    c.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
    for k in 0..6 {
        c.load_identity().unwrap();
        c.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
        c.mult_matrix(Mat4::translate(-1.5 + 0.6 * k as f32, 0.3 * (k % 3) as f32 - 0.3, -3.0 - 0.2 * k as f32)).unwrap();
        c.color(Vec4::new(1.0, 1.0, 1.0, 0.6)).unwrap();
        let (n_lat, n_lon) = (24, 32);
        for i in 0..n_lat {
            c.begin(PrimitiveMode::QuadStrip).unwrap();
            for j in 0..=n_lon {
                for ii in [i, i + 1] {
                    let th = std::f32::consts::PI * ii as f32 / n_lat as f32;
                    let ph = 2.0 * std::f32::consts::PI * j as f32 / n_lon as f32;
                    let n = Vec3::new(th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin());
                    c.normal(n).unwrap();
                    c.vertex(Vec4::new(n.x * 0.8, n.y * 0.8, n.z * 0.8, 1.0)).unwrap();
                }
            }
            c.end().unwrap();
        }
    }
}

#[test]
fn the_image_is_the_same_on_one_thread_and_on_several() {
    let render = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let mut c = context(300, 220);
            busy_scene(&mut c);
            let data = c.framebuffer().unwrap().color.data.clone();
            data
        })
    };
    let one = render(1);
    assert!(one.iter().any(|&b| b != 0));
    assert_eq!(one, render(2));
    assert_eq!(one, render(3));
}

#[test]
fn copy_state_takes_only_the_groups_asked_for() {
    let mut src = context(4, 4);
    let mut dst = context(4, 4);
    src.line_width(3.0).unwrap();
    src.set_enabled(Cap::Lighting, true).unwrap();
    src.clear_color(Vec4::new(0.5, 0.25, 0.0, 1.0)).unwrap();
    dst.copy_state_from(&src, luz_core::gl::LINE_BIT | luz_core::gl::ENABLE_BIT);
    assert_eq!(dst.state.raster.line_width, 3.0);
    assert!(dst.is_enabled(Cap::Lighting));
    assert_eq!(dst.state.ops.clear_color, Vec4::ZERO, "COLOR_BUFFER_BIT was not asked for");
}

#[test]
fn texture_bit_restores_the_bound_objects_parameters() {
    use luz_texture::{TexParam, TextureTarget};
    let mut c = context(4, 4);
    let name = c.gen_textures(1).unwrap()[0];
    c.bind_texture(TextureTarget::Texture2D, name).unwrap();
    c.push_attrib(luz_core::gl::TEXTURE_BIT).unwrap();
    c.tex_parameter(TextureTarget::Texture2D, TexParam::MinFilter, &[luz_core::gl::NEAREST as f32]).unwrap();
    c.pop_attrib().unwrap();
    let t = c.bound_texture(TextureTarget::Texture2D);
    let (v, _) = t.read().unwrap().get_parameter(TexParam::MinFilter);
    assert_eq!(v[0] as u32, luz_core::gl::NEAREST_MIPMAP_LINEAR);
}
