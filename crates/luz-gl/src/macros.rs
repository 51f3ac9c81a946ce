//! Macros that stamp out the many forms of one GL command (glVertex3f, glVertex3fv, …).
//! Each invocation defines exactly one exported function and names it first, so the build
//! script's table of entry points finds it.

/// `alias!(glFooARB = glFoo(a: T, …) -> R)`: another exported name for an entry point.
macro_rules! alias {
    ($alias:ident = $target:ident ( $($a:ident : $t:ty),* ) $(-> $r:ty)?) => {
        #[no_mangle]
        #[allow(unused_unsafe)]
        pub unsafe extern "C" fn $alias($($a: $t),*) $(-> $r)? {
            // SAFETY: the same contract as the entry point it names, which it calls unchanged.
            unsafe { $target($($a),*) }
        }
    };
}

/// `attr!(glColor3ub, (r: u8, g: u8, b: u8) => |c| c.color(...))`: a scalar-argument command
/// that display lists compile.
macro_rules! attr {
    ($name:ident, ($($a:ident : $t:ty),*) => $body:expr) => {
        #[no_mangle]
        pub extern "C" fn $name($($a: $t),*) {
            let f = $body;
            $crate::cmd(move |c| f(c));
        }
    };
}

/// `read_vector!(v, T, N)`: the N values at `v` (inside an `unsafe fn` whose caller vouches for
/// the pointer), or `None` with GL_INVALID_VALUE recorded for a NULL pointer.
macro_rules! read_vector {
    ($v:ident, $t:ty, $n:literal) => {{
        // SAFETY: the entry point's caller passes a pointer to N values or NULL, by the GL
        // command's contract.
        let vals = unsafe { $crate::convert::read_array::<$t, $n>($v) };
        if vals.is_none() {
            $crate::error_in_primitive(luz_core::GlError::InvalidValue);
        }
        vals
    }};
}

/// `attrv!(glColor3ubv, u8, 3 => |v: [u8; 3]| move |c| …)`: the vector form: reads N values from
/// the pointer (a NULL pointer is GL_INVALID_VALUE) and runs the scalar body.
macro_rules! attrv {
    ($name:ident, $t:ty, $n:literal => $body:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(v: *const $t) {
            let Some(vals) = read_vector!(v, $t, $n) else { return };
            let f = $body(vals);
            $crate::cmd(move |c| f(c));
        }
    };
}

/// `command!(glVertex2f, (x: f32, y: f32) => Command::Vertex(..))`: a scalar-argument command
/// that display lists store inline ([`luz::list::Command`]).
macro_rules! command {
    ($name:ident, ($($a:ident : $t:ty),*) => $body:expr) => {
        #[no_mangle]
        pub extern "C" fn $name($($a: $t),*) {
            let command: luz::list::Command = $body;
            $crate::with_ctx(|c| c.engine.submit_command(command));
        }
    };
}

/// `commandv!(glVertex2fv, f32, 2 => |v: [f32; 2]| Command::Vertex(..))`: the vector form of
/// [`command!`]: reads N values from the pointer (a NULL pointer is GL_INVALID_VALUE).
macro_rules! commandv {
    ($name:ident, $t:ty, $n:literal => $body:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(v: *const $t) {
            let Some(vals) = read_vector!(v, $t, $n) else { return };
            let command: luz::list::Command = $body(vals);
            $crate::with_ctx(|c| c.engine.submit_command(command));
        }
    };
}
