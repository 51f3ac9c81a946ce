//! Object labels (GL_KHR_debug section 5.5.8): glObjectLabel, glGetObjectLabel, glObjectPtrLabel,
//! glGetObjectPtrLabel.
//!
//! In: an identifier decoded at the boundary ([`LabelKind`]), a name and the label text (already
//! checked against MAX_LABEL_LENGTH there). Out: the label kept in the object's name space
//! (crate::shared::Namespace::labels), so it is shared like the object and goes with it.
//! Invariants: a name labels only an object of that kind that exists (a name glGen* returned
//! counts, as in Mesa, which makes the object at glGen* time); luz has no shaders, programs,
//! vertex arrays, pipelines, transform feedbacks, samplers, renderbuffers, framebuffers or sync
//! objects, so no name of those kinds is valid (GL_INVALID_VALUE).

use crate::context::Context;
use crate::shared::{lock, Namespace};
use luz_core::{gl, GlError, GlResult};

/// Table 5.1 of KHR_debug: the kinds of object a label can name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LabelKind {
    Buffer,
    Texture,
    Query,
    DisplayList,
    /// A kind of object luz does not have (SHADER, PROGRAM, VERTEX_ARRAY, ...).
    Absent,
}

impl LabelKind {
    pub fn from_gl(e: u32) -> Option<LabelKind> {
        Some(match e {
            gl::BUFFER => LabelKind::Buffer,
            gl::TEXTURE => LabelKind::Texture,
            gl::QUERY => LabelKind::Query,
            gl::DISPLAY_LIST => LabelKind::DisplayList,
            gl::SHADER
            | gl::PROGRAM
            | gl::VERTEX_ARRAY
            | gl::PROGRAM_PIPELINE
            | gl::TRANSFORM_FEEDBACK
            | gl::SAMPLER
            | gl::RENDERBUFFER
            | gl::FRAMEBUFFER => LabelKind::Absent,
            _ => return None,
        })
    }
}

/// Runs `f` on the labels of `name` when it names an object of its name space.
fn with_labels<T, R>(ns: &mut Namespace<T>, name: u32, f: impl FnOnce(&mut std::collections::BTreeMap<u32, String>) -> R) -> GlResult<R> {
    if name == 0 || !ns.names.contains_key(&name) {
        return Err(GlError::InvalidValue);
    }
    Ok(f(&mut ns.labels))
}

impl Context {
    fn labels_of<R>(&mut self, kind: LabelKind, name: u32, f: impl FnOnce(&mut std::collections::BTreeMap<u32, String>) -> R) -> GlResult<R> {
        match kind {
            LabelKind::Buffer => with_labels(&mut lock(&self.shared.buffers), name, f),
            LabelKind::Texture => with_labels(&mut lock(&self.shared.textures), name, f),
            LabelKind::DisplayList => with_labels(&mut lock(&self.shared.lists), name, f),
            LabelKind::Query => with_labels(&mut self.queries.objects, name, f),
            LabelKind::Absent => Err(GlError::InvalidValue),
        }
    }

    /// glObjectLabel: `None` (a NULL label) removes it.
    pub fn object_label(&mut self, kind: LabelKind, name: u32, label: Option<String>) -> GlResult {
        self.outside_begin_end()?;
        self.labels_of(kind, name, |labels| match label {
            Some(l) if !l.is_empty() => {
                labels.insert(name, l);
            }
            _ => {
                labels.remove(&name);
            }
        })
    }

    /// glGetObjectLabel: the label, empty when there is none.
    pub fn get_object_label(&mut self, kind: LabelKind, name: u32) -> GlResult<String> {
        self.outside_begin_end()?;
        self.labels_of(kind, name, |labels| labels.get(&name).cloned().unwrap_or_default())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_need_an_object_and_go_with_it() {
        let mut c = crate::context::test_context(4, 4);
        assert_eq!(c.object_label(LabelKind::Texture, 5, Some("x".into())), Err(GlError::InvalidValue));
        let t = c.gen_textures(1).unwrap()[0];
        c.object_label(LabelKind::Texture, t, Some("wood".into())).unwrap();
        assert_eq!(c.get_object_label(LabelKind::Texture, t).unwrap(), "wood");
        c.object_label(LabelKind::Texture, t, None).unwrap();
        assert_eq!(c.get_object_label(LabelKind::Texture, t).unwrap(), "");
        c.object_label(LabelKind::Texture, t, Some("wood".into())).unwrap();
        c.delete_textures(&[t]).unwrap();
        let again = c.gen_textures(1).unwrap()[0];
        assert_eq!(again, t);
        assert_eq!(c.get_object_label(LabelKind::Texture, again).unwrap(), "", "a new object has no label");
        let l = c.gen_lists(1).unwrap();
        c.object_label(LabelKind::DisplayList, l, Some("scene".into())).unwrap();
        assert_eq!(c.get_object_label(LabelKind::DisplayList, l).unwrap(), "scene");
        assert_eq!(c.object_label(LabelKind::Absent, 1, None), Err(GlError::InvalidValue));
    }
}
