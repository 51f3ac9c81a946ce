//! Objects that contexts created with a share list have in common (OpenGL 1.5 appendix D):
//! display lists, texture objects and buffer objects.
//!
//! In: names and objects from the commands that create and delete them. Out: `Arc`s the
//! contexts hold while they use an object. Invariants: name 0 is never stored; a deleted object
//! lives on while a context still has it bound (its `Arc`), as the spec's "deleted objects stay
//! in use where bound" asks.

use crate::buffer::Buffer;
use crate::list::DisplayList;
use luz_texture::Texture;
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex, MutexGuard, RwLock};

/// The most names of one kind a share group holds (each costs a map entry).
pub const MAX_GEN_NAMES: usize = 1 << 24;

/// One kind of named object. `None` marks a name that glGen* reserved but no object has yet.
pub struct Namespace<T> {
    pub names: BTreeMap<u32, Option<T>>,
    /// The debug labels of names (GL_KHR_debug, crate::label): part of the object, so they go
    /// when the name does.
    pub labels: BTreeMap<u32, String>,
}

impl<T> Default for Namespace<T> {
    fn default() -> Self {
        Namespace { names: BTreeMap::new(), labels: BTreeMap::new() }
    }
}

impl<T> Namespace<T> {
    /// `n` unused names (glGenTextures, glGenBuffers), reserved; `None` if the name space is
    /// full or `n` is more names than luz keeps ([`MAX_GEN_NAMES`]: the caller reports
    /// GL_OUT_OF_MEMORY instead of attempting the allocation).
    pub fn gen(&mut self, n: usize) -> Option<Vec<u32>> {
        if n > MAX_GEN_NAMES || self.names.len() + n > MAX_GEN_NAMES {
            return None;
        }
        let mut out = Vec::with_capacity(n.min(1 << 16));
        let mut candidate = 1u32;
        while out.len() < n {
            if !self.names.contains_key(&candidate) {
                self.names.insert(candidate, None);
                out.push(candidate);
            }
            candidate = candidate.checked_add(1)?;
        }
        Some(out)
    }
    /// The first name of `n` consecutive unused names (glGenLists), reserved; 0 if none.
    pub fn gen_range(&mut self, n: u32) -> u32 {
        if n == 0 {
            return 0;
        }
        let mut start = 1u32;
        'search: loop {
            let Some(end) = start.checked_add(n - 1) else { return 0 };
            if let Some((&used, _)) = self.names.range(start..=end).next_back() {
                start = match used.checked_add(1) {
                    Some(s) => s,
                    None => return 0,
                };
                continue 'search;
            }
            for name in start..=end {
                self.names.insert(name, None);
            }
            return start;
        }
    }
    pub fn get(&self, name: u32) -> Option<&T> {
        self.names.get(&name).and_then(|o| o.as_ref())
    }
    pub fn is_object(&self, name: u32) -> bool {
        self.get(name).is_some()
    }
    pub fn insert(&mut self, name: u32, obj: T) {
        if name != 0 {
            self.names.insert(name, Some(obj));
        }
    }
    pub fn remove(&mut self, name: u32) -> Option<T> {
        self.labels.remove(&name);
        self.names.remove(&name).flatten()
    }
}

/// The objects a share group holds.
#[derive(Default)]
pub struct Shared {
    pub lists: Mutex<Namespace<Arc<DisplayList>>>,
    pub textures: Mutex<Namespace<Arc<RwLock<Texture>>>>,
    pub buffers: Mutex<Namespace<Arc<RwLock<Buffer>>>>,
}

/// Locks a mutex, taking the data even if another thread panicked while holding it (the
/// objects stay consistent: every change to them is a whole assignment).
pub fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gen_skips_used_names_and_ranges_are_consecutive() {
        let mut ns: Namespace<u8> = Namespace::default();
        ns.insert(2, 7);
        assert_eq!(ns.gen(3).unwrap(), vec![1, 3, 4]);
        let start = ns.gen_range(3);
        assert_eq!(start, 5);
        assert!(ns.names.contains_key(&7));
        assert!(!ns.is_object(5));
        ns.insert(10, 1);
        assert_eq!(ns.gen_range(3), 11);
        assert_eq!(ns.gen_range(0), 0);
        assert!(ns.gen(i32::MAX as usize).is_none(), "an absurd count is refused, not allocated");
    }
}
