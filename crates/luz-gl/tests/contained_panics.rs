//! A panic in a rasterizer band worker (a rayon thread, not the caller) is contained at the C
//! boundary: the call records GL_OUT_OF_MEMORY, the process goes on, and the context, its
//! framebuffer lock included, keeps working for the next commands (issue 12).

use luz_core::gl;
use luz_gl::gl::immediate::{glBegin, glColor3f, glEnd, glVertex2f};
use luz_gl::gl::misc::{glFinish, glGetError};
use luz_gl::gl::state::{glClear, glClearColor};
use luz_gl::osmesa::{OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaMakeCurrent};

const SIDE: usize = 256;

/// 2 * 16 * 16 triangles over the whole window (x, y in [-1, 1]): many in every 64x64 tile,
/// so the pass is split into bands and run in parallel.
fn draw_grid(rgb: [f32; 3]) {
    glColor3f(rgb[0], rgb[1], rgb[2]);
    glBegin(gl::TRIANGLES);
    let step = 2.0 / 16.0;
    for j in 0..16 {
        for i in 0..16 {
            let (x, y) = (-1.0 + i as f32 * step, -1.0 + j as f32 * step);
            for (a, b) in [(0.0, 0.0), (step, 0.0), (step, step), (0.0, 0.0), (step, step), (0.0, step)] {
                glVertex2f(x + a, y + b);
            }
        }
    }
    glEnd();
}

#[test]
fn a_band_worker_panic_is_gl_out_of_memory_and_the_context_goes_on() {
    // Two workers at least, whatever the machine.
    let _ = rayon::ThreadPoolBuilder::new().num_threads(4).build_global();
    let ctx = OSMesaCreateContextExt(gl::OSMESA_RGBA, 24, 8, 0, std::ptr::null_mut());
    let mut buf = vec![0u8; SIDE * SIDE * 4];
    assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, SIDE as i32, SIDE as i32), 1);
    let all = |rgba: [u8; 4], buf: &[u8]| buf.chunks(4).all(|p| p == rgba);

    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(gl::COLOR_BUFFER_BIT);
    luz::fault::arm_band_panic();
    draw_grid([0.0, 1.0, 0.0]);
    assert!(!luz::fault::band_panic_armed(), "the draw ran its bands in parallel and took the panic");
    assert_eq!(glGetError(), gl::OUT_OF_MEMORY);

    // The same context draws again through the same framebuffer lock, from the start.
    glClear(gl::COLOR_BUFFER_BIT);
    draw_grid([1.0, 1.0, 1.0]);
    glFinish();
    assert_eq!(glGetError(), gl::NO_ERROR);
    assert!(all([255, 255, 255, 255], &buf));
    glClear(gl::COLOR_BUFFER_BIT);
    glFinish();
    assert!(all([0, 0, 255, 255], &buf));
    assert_eq!(glGetError(), gl::NO_ERROR);
    OSMesaDestroyContext(ctx);
}
