//! Debug output (GL_KHR_debug, section 5.5 of the extension; OpenGL 4.3 section 20): messages for
//! the GL errors a context records and for the program's own markers, delivered to a callback or
//! kept in a log, filtered per message, in a stack of debug groups; and object labels.
//!
//! In: typed sources, types and severities (decoded at the C boundary), the program's callback as
//! opaque values ([`DebugCallback`]), labels. Out: each enabled message, synchronously, on the
//! thread that made the call: luz runs every command on the calling thread, so the callback is
//! called before the command returns whether or not DEBUG_OUTPUT_SYNCHRONOUS is enabled.
//! Invariants:
//! - DEBUG_OUTPUT starts FALSE (luz makes no debug contexts); while it is FALSE no message is made,
//!   logged or delivered, and glDebugMessageInsert does nothing.
//! - Whether a message is enabled is decided by the rules of glDebugMessageControl of the active
//!   group, the last matching one winning over the default (enabled unless its severity is LOW).
//!   That is the specification's "enabled state stored individually for each message", kept as the
//!   rules that set it; a rule that covers an earlier one replaces it, so the list stays small.
//! - Each message text is shorter than MAX_DEBUG_MESSAGE_LENGTH; the log holds at most
//!   MAX_DEBUG_LOGGED_MESSAGES messages and drops newer ones when full; the group stack is at most
//!   MAX_DEBUG_GROUP_STACK_DEPTH deep (the default group included).
//! - Debug state is not part of any attribute group (KHR_debug's state tables say "-").

use crate::context::Context;
use luz_core::{gl, GlError, GlResult};
use std::collections::VecDeque;

/// MAX_DEBUG_MESSAGE_LENGTH (at least 1; Mesa's value): the longest message text, its NUL included.
pub const MAX_DEBUG_MESSAGE_LENGTH: usize = 4096;
/// MAX_DEBUG_LOGGED_MESSAGES (at least 1; Mesa's value).
pub const MAX_DEBUG_LOGGED_MESSAGES: usize = 10;
/// MAX_DEBUG_GROUP_STACK_DEPTH (at least 64, Mesa's value).
pub const MAX_DEBUG_GROUP_STACK_DEPTH: usize = 64;
/// MAX_LABEL_LENGTH (at least 256, Mesa's value): the longest label, its NUL included.
pub const MAX_LABEL_LENGTH: usize = 256;
/// The most message rules and ids one group keeps; a glDebugMessageControl past it is
/// GL_OUT_OF_MEMORY (each id costs memory, and the count comes from the program).
const MAX_RULE_IDS: usize = 1 << 20;

/// Table 5.3: who made a message.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DebugSource {
    Api,
    WindowSystem,
    ShaderCompiler,
    ThirdParty,
    Application,
    Other,
}

/// Table 5.4: what a message is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DebugType {
    Error,
    DeprecatedBehavior,
    UndefinedBehavior,
    Portability,
    Performance,
    Other,
    Marker,
    PushGroup,
    PopGroup,
}

/// Table 5.5: how much a message matters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DebugSeverity {
    High,
    Medium,
    Low,
    Notification,
}

impl DebugSource {
    pub fn from_gl(e: u32) -> Option<DebugSource> {
        Some(match e {
            gl::DEBUG_SOURCE_API => DebugSource::Api,
            gl::DEBUG_SOURCE_WINDOW_SYSTEM => DebugSource::WindowSystem,
            gl::DEBUG_SOURCE_SHADER_COMPILER => DebugSource::ShaderCompiler,
            gl::DEBUG_SOURCE_THIRD_PARTY => DebugSource::ThirdParty,
            gl::DEBUG_SOURCE_APPLICATION => DebugSource::Application,
            gl::DEBUG_SOURCE_OTHER => DebugSource::Other,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            DebugSource::Api => gl::DEBUG_SOURCE_API,
            DebugSource::WindowSystem => gl::DEBUG_SOURCE_WINDOW_SYSTEM,
            DebugSource::ShaderCompiler => gl::DEBUG_SOURCE_SHADER_COMPILER,
            DebugSource::ThirdParty => gl::DEBUG_SOURCE_THIRD_PARTY,
            DebugSource::Application => gl::DEBUG_SOURCE_APPLICATION,
            DebugSource::Other => gl::DEBUG_SOURCE_OTHER,
        }
    }
    /// The sources a program may insert messages and push groups from (section 5.5.5).
    pub fn is_external(self) -> bool {
        matches!(self, DebugSource::Application | DebugSource::ThirdParty)
    }
}

impl DebugType {
    pub fn from_gl(e: u32) -> Option<DebugType> {
        Some(match e {
            gl::DEBUG_TYPE_ERROR => DebugType::Error,
            gl::DEBUG_TYPE_DEPRECATED_BEHAVIOR => DebugType::DeprecatedBehavior,
            gl::DEBUG_TYPE_UNDEFINED_BEHAVIOR => DebugType::UndefinedBehavior,
            gl::DEBUG_TYPE_PORTABILITY => DebugType::Portability,
            gl::DEBUG_TYPE_PERFORMANCE => DebugType::Performance,
            gl::DEBUG_TYPE_OTHER => DebugType::Other,
            gl::DEBUG_TYPE_MARKER => DebugType::Marker,
            gl::DEBUG_TYPE_PUSH_GROUP => DebugType::PushGroup,
            gl::DEBUG_TYPE_POP_GROUP => DebugType::PopGroup,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            DebugType::Error => gl::DEBUG_TYPE_ERROR,
            DebugType::DeprecatedBehavior => gl::DEBUG_TYPE_DEPRECATED_BEHAVIOR,
            DebugType::UndefinedBehavior => gl::DEBUG_TYPE_UNDEFINED_BEHAVIOR,
            DebugType::Portability => gl::DEBUG_TYPE_PORTABILITY,
            DebugType::Performance => gl::DEBUG_TYPE_PERFORMANCE,
            DebugType::Other => gl::DEBUG_TYPE_OTHER,
            DebugType::Marker => gl::DEBUG_TYPE_MARKER,
            DebugType::PushGroup => gl::DEBUG_TYPE_PUSH_GROUP,
            DebugType::PopGroup => gl::DEBUG_TYPE_POP_GROUP,
        }
    }
}

impl DebugSeverity {
    pub fn from_gl(e: u32) -> Option<DebugSeverity> {
        Some(match e {
            gl::DEBUG_SEVERITY_HIGH => DebugSeverity::High,
            gl::DEBUG_SEVERITY_MEDIUM => DebugSeverity::Medium,
            gl::DEBUG_SEVERITY_LOW => DebugSeverity::Low,
            gl::DEBUG_SEVERITY_NOTIFICATION => DebugSeverity::Notification,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            DebugSeverity::High => gl::DEBUG_SEVERITY_HIGH,
            DebugSeverity::Medium => gl::DEBUG_SEVERITY_MEDIUM,
            DebugSeverity::Low => gl::DEBUG_SEVERITY_LOW,
            DebugSeverity::Notification => gl::DEBUG_SEVERITY_NOTIFICATION,
        }
    }
}

/// One message: its identity (source, type, id), severity and text.
#[derive(Clone, Debug, PartialEq)]
pub struct DebugMessage {
    pub source: DebugSource,
    pub ty: DebugType,
    pub id: u32,
    pub severity: DebugSeverity,
    pub text: String,
}

/// The program's callback as the C boundary gave it: two addresses the engine never looks into,
/// and the boundary's function that calls the program with a message.
#[derive(Clone, Copy, Debug)]
pub struct DebugCallback {
    pub function: usize,
    pub user_param: usize,
    pub deliver: fn(&DebugCallback, &DebugMessage),
}

/// Which messages a glDebugMessageControl call refers to: `None` is GL_DONT_CARE; `ids`, when
/// given, are ids of the one source and type named.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct DebugFilter {
    pub source: Option<DebugSource>,
    pub ty: Option<DebugType>,
    pub severity: Option<DebugSeverity>,
    pub ids: Option<Vec<u32>>,
}

impl DebugFilter {
    fn matches(&self, m: &DebugMessage) -> bool {
        self.source.is_none_or(|s| s == m.source)
            && self.ty.is_none_or(|t| t == m.ty)
            && self.severity.is_none_or(|s| s == m.severity)
            && self.ids.as_ref().is_none_or(|ids| ids.contains(&m.id))
    }
    /// Whether every message `other` refers to, this filter refers to too.
    fn covers(&self, other: &DebugFilter) -> bool {
        let part = |a: Option<u32>, b: Option<u32>| a.is_none() || a == b;
        part(self.source.map(|s| s.to_gl()), other.source.map(|s| s.to_gl()))
            && part(self.ty.map(|t| t.to_gl()), other.ty.map(|t| t.to_gl()))
            && part(self.severity.map(|s| s.to_gl()), other.severity.map(|s| s.to_gl()))
            && match (&self.ids, &other.ids) {
                (None, _) => true,
                (Some(_), None) => false,
                (Some(a), Some(b)) => b.iter().all(|id| a.contains(id)),
            }
    }
}

#[derive(Clone, Debug)]
struct Rule {
    filter: DebugFilter,
    enabled: bool,
}

/// A debug group: the push message it was made with, and its message rules.
#[derive(Clone, Debug)]
struct DebugGroup {
    source: DebugSource,
    id: u32,
    text: String,
    rules: Vec<Rule>,
}

impl DebugGroup {
    fn default_group() -> DebugGroup {
        DebugGroup { source: DebugSource::Api, id: 0, text: String::new(), rules: Vec::new() }
    }
    fn enabled(&self, m: &DebugMessage) -> bool {
        match self.rules.iter().rev().find(|r| r.filter.matches(m)) {
            Some(r) => r.enabled,
            None => m.severity != DebugSeverity::Low,
        }
    }
    fn id_count(&self) -> usize {
        self.rules.iter().map(|r| 1 + r.filter.ids.as_ref().map_or(0, |v| v.len())).sum()
    }
}

/// A context's debug output state.
#[derive(Clone, Debug)]
pub struct DebugState {
    pub output: bool,
    pub synchronous: bool,
    pub callback: Option<DebugCallback>,
    log: VecDeque<DebugMessage>,
    /// The group stack; groups[0] is the default group and is never popped.
    groups: Vec<DebugGroup>,
}

impl Default for DebugState {
    fn default() -> Self {
        DebugState {
            output: false,
            synchronous: false,
            callback: None,
            log: VecDeque::new(),
            groups: vec![DebugGroup::default_group()],
        }
    }
}

/// The text of a message, cut to MAX_DEBUG_MESSAGE_LENGTH - 1 bytes at a character boundary.
fn bounded(mut text: String) -> String {
    if text.len() >= MAX_DEBUG_MESSAGE_LENGTH {
        let mut end = MAX_DEBUG_MESSAGE_LENGTH - 1;
        while !text.is_char_boundary(end) {
            end -= 1;
        }
        text.truncate(end);
    }
    text
}

impl DebugState {
    /// Makes message `m`: filtered, then delivered to the callback or logged.
    pub fn emit(&mut self, m: DebugMessage) {
        if !self.output || !self.groups.last().is_some_and(|g| g.enabled(&m)) {
            return;
        }
        let m = DebugMessage { text: bounded(m.text), ..m };
        match self.callback {
            Some(cb) => (cb.deliver)(&cb, &m),
            None if self.log.len() < MAX_DEBUG_LOGGED_MESSAGES => self.log.push_back(m),
            None => {}
        }
    }

    /// The message for a recorded GL error (source API, type ERROR, severity HIGH; the id is the
    /// error's code, so a program can filter one kind of error).
    pub fn emit_error(&mut self, e: GlError) {
        if !self.output {
            return;
        }
        let name = e.name();
        self.emit(DebugMessage {
            source: DebugSource::Api,
            ty: DebugType::Error,
            id: e.code(),
            severity: DebugSeverity::High,
            text: format!("{name} recorded"),
        });
    }

    pub fn logged(&self) -> usize {
        self.log.len()
    }

    /// DEBUG_NEXT_LOGGED_MESSAGE_LENGTH: the oldest logged message's length with its NUL, or 0.
    pub fn next_logged_length(&self) -> usize {
        self.log.front().map_or(0, |m| m.text.len() + 1)
    }

    pub fn group_depth(&self) -> usize {
        self.groups.len()
    }
}

/// The debug output values of glGet (KHR_debug's state tables), or `None` for another name.
pub fn debug_value(d: &DebugState, pname: u32) -> Option<crate::get::GetValue> {
    use crate::get::GetValue;
    Some(GetValue::int(match pname {
        gl::MAX_DEBUG_MESSAGE_LENGTH => MAX_DEBUG_MESSAGE_LENGTH as i64,
        gl::MAX_DEBUG_LOGGED_MESSAGES => MAX_DEBUG_LOGGED_MESSAGES as i64,
        gl::MAX_DEBUG_GROUP_STACK_DEPTH => MAX_DEBUG_GROUP_STACK_DEPTH as i64,
        gl::MAX_LABEL_LENGTH => MAX_LABEL_LENGTH as i64,
        gl::DEBUG_LOGGED_MESSAGES => d.logged() as i64,
        gl::DEBUG_NEXT_LOGGED_MESSAGE_LENGTH => d.next_logged_length() as i64,
        gl::DEBUG_GROUP_STACK_DEPTH => d.group_depth() as i64,
        _ => return None,
    }))
}

impl Context {
    /// glDebugMessageControl (section 5.5.4): sets the enabled state of the messages `filter`
    /// refers to, in the active debug group.
    pub fn debug_message_control(&mut self, filter: DebugFilter, enabled: bool) -> GlResult {
        self.outside_begin_end()?;
        if filter.ids.as_ref().is_some_and(|ids| !ids.is_empty())
            && (filter.source.is_none() || filter.ty.is_none() || filter.severity.is_some())
        {
            return Err(GlError::InvalidOperation);
        }
        let filter = DebugFilter { ids: filter.ids.filter(|ids| !ids.is_empty()), ..filter };
        let group = self.debug.groups.last_mut().expect("the default group is never popped");
        let added = 1 + filter.ids.as_ref().map_or(0, |v| v.len());
        group.rules.retain(|r| !filter.covers(&r.filter));
        if group.id_count() + added > MAX_RULE_IDS || group.rules.try_reserve(1).is_err() {
            return Err(GlError::OutOfMemory);
        }
        group.rules.push(Rule { filter, enabled });
        Ok(())
    }

    /// glDebugMessageInsert (section 5.5.5). `text` is already checked against
    /// MAX_DEBUG_MESSAGE_LENGTH by the boundary, which reads it.
    pub fn debug_message_insert(&mut self, m: DebugMessage) -> GlResult {
        self.outside_begin_end()?;
        if !self.debug.output {
            return Ok(());
        }
        if !m.source.is_external() {
            return Err(GlError::InvalidEnum);
        }
        self.debug.emit(m);
        Ok(())
    }

    /// glDebugMessageCallback (section 5.5.2): `None` clears it, and messages go to the log.
    pub fn set_debug_callback(&mut self, cb: Option<DebugCallback>) -> GlResult {
        self.outside_begin_end()?;
        self.debug.callback = cb;
        Ok(())
    }

    pub fn debug_state(&self) -> &DebugState {
        &self.debug
    }

    /// glGetDebugMessageLog (section 6.1.15): up to `count` of the oldest logged messages, taken
    /// from the log; it stops at the first message whose text and NUL do not fit in what is left
    /// of `buf_size` bytes (`None`: the program passed no text buffer, so any size fits).
    pub fn take_debug_messages(&mut self, count: usize, buf_size: Option<usize>) -> GlResult<Vec<DebugMessage>> {
        self.outside_begin_end()?;
        let mut out = Vec::new();
        let mut room = buf_size;
        while out.len() < count {
            let Some(m) = self.debug.log.front() else { break };
            let need = m.text.len() + 1;
            if let Some(r) = room {
                if need > r {
                    break;
                }
                room = Some(r - need);
            }
            out.extend(self.debug.log.pop_front());
        }
        Ok(out)
    }

    /// glPushDebugGroup (section 5.5.6): a new group inheriting the active one's rules, and its
    /// PUSH_GROUP message.
    pub fn push_debug_group(&mut self, source: DebugSource, id: u32, text: String) -> GlResult {
        self.outside_begin_end()?;
        if !source.is_external() {
            return Err(GlError::InvalidEnum);
        }
        if self.debug.groups.len() >= MAX_DEBUG_GROUP_STACK_DEPTH {
            return Err(GlError::StackOverflow);
        }
        let top = self.debug.groups.last().expect("the default group is never popped");
        let group = DebugGroup { source, id, text: text.clone(), rules: top.rules.clone() };
        self.debug.emit(DebugMessage { source, ty: DebugType::PushGroup, id, severity: DebugSeverity::Notification, text });
        self.debug.groups.push(group);
        Ok(())
    }

    /// glPopDebugGroup (section 5.5.6): the POP_GROUP message, made in the group being left,
    /// then the parent's rules again.
    pub fn pop_debug_group(&mut self) -> GlResult {
        self.outside_begin_end()?;
        if self.debug.groups.len() <= 1 {
            return Err(GlError::StackUnderflow);
        }
        let g = self.debug.groups.last().expect("checked above").clone();
        self.debug.emit(DebugMessage {
            source: g.source,
            ty: DebugType::PopGroup,
            id: g.id,
            severity: DebugSeverity::Notification,
            text: g.text,
        });
        self.debug.groups.pop();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    static SEEN: Mutex<Vec<(usize, DebugMessage)>> = Mutex::new(Vec::new());

    fn deliver(cb: &DebugCallback, m: &DebugMessage) {
        SEEN.lock().unwrap().push((cb.user_param, m.clone()));
    }

    fn marker(id: u32, severity: DebugSeverity) -> DebugMessage {
        DebugMessage { source: DebugSource::Application, ty: DebugType::Marker, id, severity, text: format!("m{id}") }
    }

    #[test]
    fn nothing_is_made_while_debug_output_is_disabled() {
        let mut c = crate::context::test_context(4, 4);
        c.record_error(GlError::InvalidEnum);
        c.debug_message_insert(marker(1, DebugSeverity::High)).unwrap();
        assert_eq!(c.debug_state().logged(), 0);
    }

    #[test]
    fn errors_and_markers_are_logged_in_order_and_the_log_is_bounded() {
        let mut c = crate::context::test_context(4, 4);
        c.debug.output = true;
        c.record_error(GlError::InvalidEnum);
        c.record_error(GlError::InvalidValue);
        c.debug_message_insert(marker(7, DebugSeverity::Medium)).unwrap();
        assert_eq!(c.debug_state().logged(), 3);
        let first = c.take_debug_messages(1, Some(100)).unwrap();
        assert_eq!(first[0].id, gl::INVALID_ENUM);
        assert_eq!((first[0].source, first[0].ty, first[0].severity), (DebugSource::Api, DebugType::Error, DebugSeverity::High));
        assert_eq!(first[0].text, "GL_INVALID_ENUM recorded");
        // The next message does not fit in 3 bytes: nothing is taken.
        assert!(c.take_debug_messages(5, Some(3)).unwrap().is_empty());
        let rest = c.take_debug_messages(5, None).unwrap();
        assert_eq!(rest.iter().map(|m| m.id).collect::<Vec<_>>(), [gl::INVALID_VALUE, 7]);
        for i in 0..20 {
            c.debug_message_insert(marker(i, DebugSeverity::High)).unwrap();
        }
        assert_eq!(c.debug_state().logged(), MAX_DEBUG_LOGGED_MESSAGES);
        assert_eq!(c.take_debug_messages(1, None).unwrap()[0].id, 0, "newer messages are dropped");
    }

    #[test]
    fn control_rules_filter_by_severity_and_id_and_low_starts_disabled() {
        let mut c = crate::context::test_context(4, 4);
        c.debug.output = true;
        c.debug_message_insert(marker(1, DebugSeverity::Low)).unwrap();
        assert_eq!(c.debug_state().logged(), 0, "LOW is disabled at first");
        let app = |ids: Option<Vec<u32>>| DebugFilter {
            source: Some(DebugSource::Application),
            ty: Some(DebugType::Marker),
            severity: None,
            ids,
        };
        c.debug_message_control(app(Some(vec![2])), false).unwrap();
        c.debug_message_insert(marker(2, DebugSeverity::High)).unwrap();
        c.debug_message_insert(marker(3, DebugSeverity::High)).unwrap();
        assert_eq!(c.take_debug_messages(9, None).unwrap().iter().map(|m| m.id).collect::<Vec<_>>(), [3]);
        // ids with a DONT_CARE source are an error, and change nothing.
        let bad = DebugFilter { source: None, ids: Some(vec![3]), ..app(None) };
        assert_eq!(c.debug_message_control(bad, false), Err(GlError::InvalidOperation));
        // Enabling every message replaces the earlier rules.
        c.debug_message_control(DebugFilter::default(), true).unwrap();
        assert_eq!(c.debug.groups[0].rules.len(), 1);
        c.debug_message_insert(marker(2, DebugSeverity::Low)).unwrap();
        assert_eq!(c.debug_state().logged(), 1);
    }

    #[test]
    fn groups_inherit_rules_make_push_and_pop_messages_and_are_bounded() {
        let mut c = crate::context::test_context(4, 4);
        c.debug.output = true;
        c.set_debug_callback(Some(DebugCallback { function: 1, user_param: 42, deliver })).unwrap();
        c.push_debug_group(DebugSource::ThirdParty, 9, "pass".into()).unwrap();
        let off = DebugFilter { ty: Some(DebugType::Error), ..Default::default() };
        c.debug_message_control(off, false).unwrap();
        c.record_error(GlError::InvalidEnum);
        c.pop_debug_group().unwrap();
        c.take_error();
        c.record_error(GlError::InvalidValue);
        let seen: Vec<_> = SEEN.lock().unwrap().drain(..).collect();
        let kinds: Vec<_> = seen.iter().map(|(u, m)| (*u, m.ty, m.id)).collect();
        assert_eq!(
            kinds,
            [(42, DebugType::PushGroup, 9), (42, DebugType::PopGroup, 9), (42, DebugType::Error, gl::INVALID_VALUE)]
        );
        assert_eq!(c.pop_debug_group(), Err(GlError::StackUnderflow));
        assert_eq!(c.push_debug_group(DebugSource::Api, 1, String::new()), Err(GlError::InvalidEnum));
        for _ in 1..MAX_DEBUG_GROUP_STACK_DEPTH {
            c.push_debug_group(DebugSource::Application, 1, String::new()).unwrap();
        }
        assert_eq!(c.push_debug_group(DebugSource::Application, 1, String::new()), Err(GlError::StackOverflow));
        SEEN.lock().unwrap().clear();
    }

    #[test]
    fn long_texts_are_cut_below_the_maximum() {
        let t = bounded("é".repeat(MAX_DEBUG_MESSAGE_LENGTH));
        assert!(t.len() < MAX_DEBUG_MESSAGE_LENGTH);
    }
}
