//! GL_EXTENSIONS lists exactly what works: every advertised extension's entry points exist (under
//! the names the extension gives them), and nothing is advertised that this table does not know.

/// Each extension luz may advertise, with the entry points it brings (empty: tokens only).
const KNOWN: &[(&str, &[&str])] = &[
    ("GL_ARB_multitexture", &["glActiveTextureARB", "glClientActiveTextureARB", "glMultiTexCoord1fARB", "glMultiTexCoord2fvARB", "glMultiTexCoord4dARB", "glMultiTexCoord3sARB"]),
    ("GL_ARB_transpose_matrix", &["glLoadTransposeMatrixfARB", "glLoadTransposeMatrixdARB", "glMultTransposeMatrixfARB", "glMultTransposeMatrixdARB"]),
    ("GL_ARB_texture_env_add", &[]),
    ("GL_ARB_texture_env_combine", &[]),
    ("GL_ARB_texture_env_crossbar", &[]),
    ("GL_ARB_texture_env_dot3", &[]),
    ("GL_ARB_texture_border_clamp", &[]),
    ("GL_ARB_texture_mirrored_repeat", &[]),
    ("GL_ARB_texture_non_power_of_two", &[]),
    ("GL_ARB_texture_cube_map", &[]),
    ("GL_ARB_vertex_buffer_object", &["glBindBufferARB", "glDeleteBuffersARB", "glGenBuffersARB", "glIsBufferARB", "glBufferDataARB", "glBufferSubDataARB", "glGetBufferSubDataARB", "glMapBufferARB", "glUnmapBufferARB", "glGetBufferParameterivARB", "glGetBufferPointervARB"]),
    ("GL_ARB_point_parameters", &["glPointParameterfARB", "glPointParameterfvARB"]),
    ("GL_EXT_bgra", &[]),
    ("GL_EXT_blend_color", &["glBlendColorEXT"]),
    ("GL_EXT_blend_minmax", &["glBlendEquationEXT"]),
    ("GL_EXT_blend_subtract", &["glBlendEquationEXT"]),
    ("GL_EXT_blend_func_separate", &["glBlendFuncSeparateEXT"]),
    ("GL_EXT_fog_coord", &["glFogCoordfEXT", "glFogCoordfvEXT", "glFogCoorddEXT", "glFogCoorddvEXT", "glFogCoordPointerEXT"]),
    ("GL_EXT_secondary_color", &["glSecondaryColor3bEXT", "glSecondaryColor3fvEXT", "glSecondaryColor3ubEXT", "glSecondaryColor3uivEXT", "glSecondaryColorPointerEXT"]),
    ("GL_EXT_separate_specular_color", &[]),
    ("GL_EXT_texture_env_add", &[]),
    ("GL_EXT_texture_lod_bias", &[]),
    ("GL_EXT_stencil_wrap", &[]),
    ("GL_EXT_texture3D", &["glTexImage3DEXT", "glTexSubImage3DEXT"]),
    ("GL_EXT_rescale_normal", &[]),
    ("GL_EXT_draw_range_elements", &["glDrawRangeElementsEXT"]),
    ("GL_EXT_multi_draw_arrays", &["glMultiDrawArraysEXT", "glMultiDrawElementsEXT"]),
    ("GL_SGIS_generate_mipmap", &[]),
    ("GL_SGIS_texture_lod", &[]),
    ("GL_SGIS_texture_edge_clamp", &[]),
    ("GL_EXT_texture_edge_clamp", &[]),
    ("GL_EXT_vertex_array", &["glArrayElementEXT", "glColorPointerEXT", "glDrawArraysEXT", "glEdgeFlagPointerEXT", "glGetPointervEXT", "glIndexPointerEXT", "glNormalPointerEXT", "glTexCoordPointerEXT", "glVertexPointerEXT"]),
    ("GL_EXT_texture_object", &["glAreTexturesResidentEXT", "glBindTextureEXT", "glDeleteTexturesEXT", "glGenTexturesEXT", "glIsTextureEXT", "glPrioritizeTexturesEXT"]),
    ("GL_EXT_copy_texture", &["glCopyTexImage1DEXT", "glCopyTexImage2DEXT", "glCopyTexSubImage1DEXT", "glCopyTexSubImage2DEXT", "glCopyTexSubImage3DEXT"]),
    ("GL_EXT_subtexture", &["glTexSubImage1DEXT", "glTexSubImage2DEXT"]),
    ("GL_EXT_packed_pixels", &[]),
    ("GL_ARB_window_pos", &["glWindowPos2sARB", "glWindowPos2fvARB", "glWindowPos3dARB", "glWindowPos3ivARB"]),
    ("GL_MESA_window_pos", &["glWindowPos2iMESA", "glWindowPos3fvMESA", "glWindowPos4dMESA", "glWindowPos4svMESA"]),
    ("GL_ARB_occlusion_query", &["glGenQueriesARB", "glDeleteQueriesARB", "glIsQueryARB", "glBeginQueryARB", "glEndQueryARB", "glGetQueryivARB", "glGetQueryObjectivARB", "glGetQueryObjectuivARB"]),
    ("GL_ARB_depth_texture", &[]),
    ("GL_ARB_shadow", &[]),
    ("GL_EXT_shadow_funcs", &[]),
    ("GL_ARB_multisample", &["glSampleCoverageARB"]),
    ("GL_KHR_debug", &["glDebugMessageControl", "glDebugMessageInsert", "glDebugMessageCallback", "glGetDebugMessageLog", "glPushDebugGroup", "glPopDebugGroup", "glObjectLabel", "glGetObjectLabel", "glObjectPtrLabel", "glGetObjectPtrLabel", "glGetPointerv"]),
    ("GL_ARB_texture_compression", &["glCompressedTexImage1DARB", "glCompressedTexImage2DARB", "glCompressedTexImage3DARB", "glCompressedTexSubImage1DARB", "glCompressedTexSubImage2DARB", "glCompressedTexSubImage3DARB", "glGetCompressedTexImageARB"]),
];

fn advertised() -> Vec<String> {
    let s = std::str::from_utf8(luz_gl::gl::misc::EXTENSIONS).unwrap().trim_end_matches('\0');
    s.split(' ').filter(|e| !e.is_empty()).map(str::to_string).collect()
}

#[test]
fn every_advertised_extension_has_its_entry_points() {
    for ext in advertised() {
        let Some((_, procs)) = KNOWN.iter().find(|(n, _)| *n == ext) else {
            panic!("{ext} is advertised but this test does not know what it brings");
        };
        for p in *procs {
            assert!(luz_gl::implemented(p), "{ext} is advertised but {p} is missing");
        }
    }
}

#[test]
fn no_extension_is_listed_twice_and_the_string_ends_cleanly() {
    let list = advertised();
    let mut sorted = list.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), list.len());
    assert!(luz_gl::gl::misc::EXTENSIONS.ends_with(b"\0"));
}

#[test]
fn proc_address_finds_core_names_and_refuses_others() {
    assert_ne!(luz_gl::proc_address(b"glBegin"), 0);
    assert_ne!(luz_gl::proc_address(b"OSMesaMakeCurrent"), 0);
    assert_eq!(luz_gl::proc_address(b"glNoSuchFunction"), 0);
    assert_eq!(luz_gl::proc_address(b""), 0);
}
