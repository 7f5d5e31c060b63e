"""PyOpenGL's extension and version modules (OpenGL.GL.ARB.multitexture, OpenGL.GL.EXT.*,
OpenGL.GL.SGIS.*, OpenGL.GL.VERSION.GL_1_1 …), all made from the tables below.

A suffixed name is the core entry point or constant it became (glActiveTextureARB is
glActiveTexture, GL_TEXTURE0_ARB is GL_TEXTURE0); an extension glenv does not emulate still
imports, as under PyOpenGL on a driver without it: its glInit…() is False and its functions
are null (false, and calling one raises NullFunctionError naming the extension).
glGetString(GL_EXTENSIONS) lists exactly the EMULATED ones.

The names are those PyOpenGL's modules define (besides the GL types every one of them has).

Every other module PyOpenGL ships (OpenGL.GL.EXT.framebuffer_object, .NV.fog_distance, and
families without a package here, NV, ATI, APPLE…) is made on its first import by the finder
below, from the names tools/pyopengl_names.py recorded in glenv/data: PyOpenGL's constants
with their values, null functions, glInit…() False. The same data gives `from glenv.gl import *`
the rest of OpenGL.GL's names (gl_extras). Both files are read on first need only, never by
`import glenv.gl`.
"""
import functools
import importlib.abc
import importlib.util
import os
import re
import sys
import types

from ._entry import NullFunction

# extension -> the functions and constants PyOpenGL's module of it defines
EXTENSIONS = {
    "GL_ARB_multitexture": """
        GL_ACTIVE_TEXTURE_ARB GL_CLIENT_ACTIVE_TEXTURE_ARB GL_MAX_TEXTURE_UNITS_ARB
        GL_TEXTURE0_ARB GL_TEXTURE10_ARB GL_TEXTURE11_ARB GL_TEXTURE12_ARB GL_TEXTURE13_ARB
        GL_TEXTURE14_ARB GL_TEXTURE15_ARB GL_TEXTURE16_ARB GL_TEXTURE17_ARB GL_TEXTURE18_ARB
        GL_TEXTURE19_ARB GL_TEXTURE1_ARB GL_TEXTURE20_ARB GL_TEXTURE21_ARB GL_TEXTURE22_ARB
        GL_TEXTURE23_ARB GL_TEXTURE24_ARB GL_TEXTURE25_ARB GL_TEXTURE26_ARB GL_TEXTURE27_ARB
        GL_TEXTURE28_ARB GL_TEXTURE29_ARB GL_TEXTURE2_ARB GL_TEXTURE30_ARB GL_TEXTURE31_ARB
        GL_TEXTURE3_ARB GL_TEXTURE4_ARB GL_TEXTURE5_ARB GL_TEXTURE6_ARB GL_TEXTURE7_ARB
        GL_TEXTURE8_ARB GL_TEXTURE9_ARB glActiveTextureARB glClientActiveTextureARB
        glMultiTexCoord1dARB glMultiTexCoord1dvARB glMultiTexCoord1fARB
        glMultiTexCoord1fvARB glMultiTexCoord1iARB glMultiTexCoord1ivARB
        glMultiTexCoord1sARB glMultiTexCoord1svARB glMultiTexCoord2dARB
        glMultiTexCoord2dvARB glMultiTexCoord2fARB glMultiTexCoord2fvARB
        glMultiTexCoord2iARB glMultiTexCoord2ivARB glMultiTexCoord2sARB
        glMultiTexCoord2svARB glMultiTexCoord3dARB glMultiTexCoord3dvARB
        glMultiTexCoord3fARB glMultiTexCoord3fvARB glMultiTexCoord3iARB
        glMultiTexCoord3ivARB glMultiTexCoord3sARB glMultiTexCoord3svARB
        glMultiTexCoord4dARB glMultiTexCoord4dvARB glMultiTexCoord4fARB
        glMultiTexCoord4fvARB glMultiTexCoord4iARB glMultiTexCoord4ivARB
        glMultiTexCoord4sARB glMultiTexCoord4svARB
    """,
    "GL_ARB_texture_cube_map": """
        GL_MAX_CUBE_MAP_TEXTURE_SIZE_ARB GL_NORMAL_MAP_ARB GL_PROXY_TEXTURE_CUBE_MAP_ARB
        GL_REFLECTION_MAP_ARB GL_TEXTURE_BINDING_CUBE_MAP_ARB GL_TEXTURE_CUBE_MAP_ARB
        GL_TEXTURE_CUBE_MAP_NEGATIVE_X_ARB GL_TEXTURE_CUBE_MAP_NEGATIVE_Y_ARB
        GL_TEXTURE_CUBE_MAP_NEGATIVE_Z_ARB GL_TEXTURE_CUBE_MAP_POSITIVE_X_ARB
        GL_TEXTURE_CUBE_MAP_POSITIVE_Y_ARB GL_TEXTURE_CUBE_MAP_POSITIVE_Z_ARB
    """,
    "GL_EXT_texture_env_add": "",
    "GL_ARB_texture_env_add": "",
    "GL_ARB_texture_env_combine": """
        GL_ADD_SIGNED_ARB GL_COMBINE_ALPHA_ARB GL_COMBINE_ARB GL_COMBINE_RGB_ARB
        GL_CONSTANT_ARB GL_INTERPOLATE_ARB GL_OPERAND0_ALPHA_ARB GL_OPERAND0_RGB_ARB
        GL_OPERAND1_ALPHA_ARB GL_OPERAND1_RGB_ARB GL_OPERAND2_ALPHA_ARB GL_OPERAND2_RGB_ARB
        GL_PREVIOUS_ARB GL_PRIMARY_COLOR_ARB GL_RGB_SCALE_ARB GL_SOURCE0_ALPHA_ARB
        GL_SOURCE0_RGB_ARB GL_SOURCE1_ALPHA_ARB GL_SOURCE1_RGB_ARB GL_SOURCE2_ALPHA_ARB
        GL_SOURCE2_RGB_ARB GL_SUBTRACT_ARB
    """,
    "GL_EXT_texture_env_combine": """
        GL_ADD_SIGNED_EXT GL_COMBINE_ALPHA_EXT GL_COMBINE_EXT GL_COMBINE_RGB_EXT
        GL_CONSTANT_EXT GL_INTERPOLATE_EXT GL_OPERAND0_ALPHA_EXT GL_OPERAND0_RGB_EXT
        GL_OPERAND1_ALPHA_EXT GL_OPERAND1_RGB_EXT GL_OPERAND2_ALPHA_EXT GL_OPERAND2_RGB_EXT
        GL_PREVIOUS_EXT GL_PRIMARY_COLOR_EXT GL_RGB_SCALE_EXT GL_SOURCE0_ALPHA_EXT
        GL_SOURCE0_RGB_EXT GL_SOURCE1_ALPHA_EXT GL_SOURCE1_RGB_EXT GL_SOURCE2_ALPHA_EXT
        GL_SOURCE2_RGB_EXT
    """,
    "GL_ARB_texture_env_crossbar": "",
    "GL_ARB_texture_env_dot3": """
        GL_DOT3_RGBA_ARB GL_DOT3_RGB_ARB
    """,
    "GL_ARB_texture_mirrored_repeat": """
        GL_MIRRORED_REPEAT_ARB
    """,
    "GL_SGIS_generate_mipmap": """
        GL_GENERATE_MIPMAP_HINT_SGIS GL_GENERATE_MIPMAP_SGIS
    """,
    "GL_ARB_vertex_buffer_object": """
        GL_ARRAY_BUFFER_ARB GL_ARRAY_BUFFER_BINDING_ARB GL_BUFFER_ACCESS_ARB
        GL_BUFFER_MAPPED_ARB GL_BUFFER_MAP_POINTER_ARB GL_BUFFER_SIZE_ARB
        GL_BUFFER_USAGE_ARB GL_COLOR_ARRAY_BUFFER_BINDING_ARB GL_DYNAMIC_COPY_ARB
        GL_DYNAMIC_DRAW_ARB GL_DYNAMIC_READ_ARB GL_EDGE_FLAG_ARRAY_BUFFER_BINDING_ARB
        GL_ELEMENT_ARRAY_BUFFER_ARB GL_ELEMENT_ARRAY_BUFFER_BINDING_ARB
        GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING_ARB GL_INDEX_ARRAY_BUFFER_BINDING_ARB
        GL_NORMAL_ARRAY_BUFFER_BINDING_ARB GL_READ_ONLY_ARB GL_READ_WRITE_ARB
        GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING_ARB GL_STATIC_COPY_ARB GL_STATIC_DRAW_ARB
        GL_STATIC_READ_ARB GL_STREAM_COPY_ARB GL_STREAM_DRAW_ARB GL_STREAM_READ_ARB
        GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING_ARB GL_VERTEX_ARRAY_BUFFER_BINDING_ARB
        GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING_ARB GL_WEIGHT_ARRAY_BUFFER_BINDING_ARB
        GL_WRITE_ONLY_ARB glBindBufferARB glBufferDataARB glBufferSubDataARB
        glDeleteBuffersARB glGenBuffersARB glGetBufferParameterivARB glGetBufferPointervARB
        glGetBufferSubDataARB glIsBufferARB glMapBufferARB glUnmapBufferARB
    """,
    "GL_EXT_texture_filter_anisotropic": """
        GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT GL_TEXTURE_MAX_ANISOTROPY_EXT
    """,
    "GL_EXT_bgra": """
        GL_BGRA_EXT GL_BGR_EXT
    """,
    "GL_EXT_texture3D": """
        GL_MAX_3D_TEXTURE_SIZE_EXT GL_PACK_IMAGE_HEIGHT_EXT GL_PACK_SKIP_IMAGES_EXT
        GL_PROXY_TEXTURE_3D_EXT GL_TEXTURE_3D_EXT GL_TEXTURE_DEPTH_EXT GL_TEXTURE_WRAP_R_EXT
        GL_UNPACK_IMAGE_HEIGHT_EXT GL_UNPACK_SKIP_IMAGES_EXT glTexImage3DEXT
        glTexSubImage3DEXT
    """,
    "GL_EXT_texture_object": """
        GL_TEXTURE_1D_BINDING_EXT GL_TEXTURE_2D_BINDING_EXT GL_TEXTURE_3D_BINDING_EXT
        GL_TEXTURE_PRIORITY_EXT GL_TEXTURE_RESIDENT_EXT glAreTexturesResidentEXT
        glBindTextureEXT glDeleteTexturesEXT glGenTexturesEXT glIsTextureEXT
        glPrioritizeTexturesEXT
    """,
    "GL_EXT_rescale_normal": """
        GL_RESCALE_NORMAL_EXT
    """,
    "GL_SGIS_texture_lod": """
        GL_TEXTURE_BASE_LEVEL_SGIS GL_TEXTURE_MAX_LEVEL_SGIS GL_TEXTURE_MAX_LOD_SGIS
        GL_TEXTURE_MIN_LOD_SGIS
    """,
    "GL_EXT_texture_lod_bias": """
        GL_MAX_TEXTURE_LOD_BIAS_EXT GL_TEXTURE_FILTER_CONTROL_EXT GL_TEXTURE_LOD_BIAS_EXT
    """,
    "GL_SGIS_texture_edge_clamp": """
        GL_CLAMP_TO_EDGE_SGIS
    """,
    "GL_ARB_texture_border_clamp": """
        GL_CLAMP_TO_BORDER_ARB
    """,
    "GL_EXT_draw_range_elements": """
        GL_MAX_ELEMENTS_INDICES_EXT GL_MAX_ELEMENTS_VERTICES_EXT glDrawRangeElementsEXT
    """,
    "GL_ARB_transpose_matrix": """
        GL_TRANSPOSE_COLOR_MATRIX_ARB GL_TRANSPOSE_MODELVIEW_MATRIX_ARB
        GL_TRANSPOSE_PROJECTION_MATRIX_ARB GL_TRANSPOSE_TEXTURE_MATRIX_ARB
        glLoadTransposeMatrixdARB glLoadTransposeMatrixfARB glMultTransposeMatrixdARB
        glMultTransposeMatrixfARB
    """,
    "GL_ARB_vertex_shader": """
        GL_CURRENT_VERTEX_ATTRIB_ARB GL_FLOAT_MAT2_ARB GL_FLOAT_MAT3_ARB GL_FLOAT_MAT4_ARB
        GL_FLOAT_VEC2_ARB GL_FLOAT_VEC3_ARB GL_FLOAT_VEC4_ARB
        GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS_ARB GL_MAX_TEXTURE_COORDS_ARB
        GL_MAX_TEXTURE_IMAGE_UNITS_ARB GL_MAX_VARYING_FLOATS_ARB GL_MAX_VERTEX_ATTRIBS_ARB
        GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS_ARB GL_MAX_VERTEX_UNIFORM_COMPONENTS_ARB
        GL_OBJECT_ACTIVE_ATTRIBUTES_ARB GL_OBJECT_ACTIVE_ATTRIBUTE_MAX_LENGTH_ARB
        GL_VERTEX_ATTRIB_ARRAY_ENABLED_ARB GL_VERTEX_ATTRIB_ARRAY_NORMALIZED_ARB
        GL_VERTEX_ATTRIB_ARRAY_POINTER_ARB GL_VERTEX_ATTRIB_ARRAY_SIZE_ARB
        GL_VERTEX_ATTRIB_ARRAY_STRIDE_ARB GL_VERTEX_ATTRIB_ARRAY_TYPE_ARB
        GL_VERTEX_PROGRAM_POINT_SIZE_ARB GL_VERTEX_PROGRAM_TWO_SIDE_ARB GL_VERTEX_SHADER_ARB
        glBindAttribLocationARB glDisableVertexAttribArrayARB glEnableVertexAttribArrayARB
        glGetActiveAttribARB glGetAttribLocationARB glGetVertexAttribPointervARB
        glGetVertexAttribdvARB glGetVertexAttribfvARB glGetVertexAttribivARB
        glVertexAttrib1dARB glVertexAttrib1dvARB glVertexAttrib1fARB glVertexAttrib1fvARB
        glVertexAttrib1sARB glVertexAttrib1svARB glVertexAttrib2dARB glVertexAttrib2dvARB
        glVertexAttrib2fARB glVertexAttrib2fvARB glVertexAttrib2sARB glVertexAttrib2svARB
        glVertexAttrib3dARB glVertexAttrib3dvARB glVertexAttrib3fARB glVertexAttrib3fvARB
        glVertexAttrib3sARB glVertexAttrib3svARB glVertexAttrib4NbvARB glVertexAttrib4NivARB
        glVertexAttrib4NsvARB glVertexAttrib4NubARB glVertexAttrib4NubvARB
        glVertexAttrib4NuivARB glVertexAttrib4NusvARB glVertexAttrib4bvARB
        glVertexAttrib4dARB glVertexAttrib4dvARB glVertexAttrib4fARB glVertexAttrib4fvARB
        glVertexAttrib4ivARB glVertexAttrib4sARB glVertexAttrib4svARB glVertexAttrib4ubvARB
        glVertexAttrib4uivARB glVertexAttrib4usvARB glVertexAttribPointerARB
    """,
    "GL_ARB_fragment_shader": """
        GL_FRAGMENT_SHADER_ARB GL_FRAGMENT_SHADER_DERIVATIVE_HINT_ARB
        GL_MAX_FRAGMENT_UNIFORM_COMPONENTS_ARB
    """,
    "GL_ARB_shader_objects": """
        GL_BOOL_ARB GL_BOOL_VEC2_ARB GL_BOOL_VEC3_ARB GL_BOOL_VEC4_ARB GL_FLOAT_MAT2_ARB
        GL_FLOAT_MAT3_ARB GL_FLOAT_MAT4_ARB GL_FLOAT_VEC2_ARB GL_FLOAT_VEC3_ARB
        GL_FLOAT_VEC4_ARB GL_INT_VEC2_ARB GL_INT_VEC3_ARB GL_INT_VEC4_ARB
        GL_OBJECT_ACTIVE_UNIFORMS_ARB GL_OBJECT_ACTIVE_UNIFORM_MAX_LENGTH_ARB
        GL_OBJECT_ATTACHED_OBJECTS_ARB GL_OBJECT_COMPILE_STATUS_ARB
        GL_OBJECT_DELETE_STATUS_ARB GL_OBJECT_INFO_LOG_LENGTH_ARB GL_OBJECT_LINK_STATUS_ARB
        GL_OBJECT_SHADER_SOURCE_LENGTH_ARB GL_OBJECT_SUBTYPE_ARB GL_OBJECT_TYPE_ARB
        GL_OBJECT_VALIDATE_STATUS_ARB GL_PROGRAM_OBJECT_ARB GL_SAMPLER_1D_ARB
        GL_SAMPLER_1D_SHADOW_ARB GL_SAMPLER_2D_ARB GL_SAMPLER_2D_RECT_ARB
        GL_SAMPLER_2D_RECT_SHADOW_ARB GL_SAMPLER_2D_SHADOW_ARB GL_SAMPLER_3D_ARB
        GL_SAMPLER_CUBE_ARB GL_SHADER_OBJECT_ARB glAttachObjectARB glCompileShaderARB
        glCreateProgramObjectARB glCreateShaderObjectARB glDeleteObjectARB glDetachObjectARB
        glGetActiveUniformARB glGetAttachedObjectsARB glGetHandleARB glGetInfoLogARB
        glGetObjectParameterfvARB glGetObjectParameterivARB glGetShaderSourceARB
        glGetUniformLocationARB glGetUniformfvARB glGetUniformivARB glLinkProgramARB
        glShaderSourceARB glUniform1fARB glUniform1fvARB glUniform1iARB glUniform1ivARB
        glUniform2fARB glUniform2fvARB glUniform2iARB glUniform2ivARB glUniform3fARB
        glUniform3fvARB glUniform3iARB glUniform3ivARB glUniform4fARB glUniform4fvARB
        glUniform4iARB glUniform4ivARB glUniformMatrix2fvARB glUniformMatrix3fvARB
        glUniformMatrix4fvARB glUseProgramObjectARB glValidateProgramARB
    """,
    "GL_ARB_point_parameters": """
        GL_POINT_DISTANCE_ATTENUATION_ARB GL_POINT_FADE_THRESHOLD_SIZE_ARB GL_POINT_SIZE_MAX_ARB
        GL_POINT_SIZE_MIN_ARB glPointParameterfARB glPointParameterfvARB
    """,
    "GL_EXT_point_parameters": """
        GL_DISTANCE_ATTENUATION_EXT GL_POINT_FADE_THRESHOLD_SIZE_EXT GL_POINT_SIZE_MAX_EXT
        GL_POINT_SIZE_MIN_EXT glPointParameterfEXT glPointParameterfvEXT
    """,
    "GL_ARB_point_sprite": "GL_COORD_REPLACE_ARB GL_POINT_SPRITE_ARB",
    "GL_EXT_fog_coord": """
        GL_CURRENT_FOG_COORDINATE_EXT GL_FOG_COORDINATE_ARRAY_EXT
        GL_FOG_COORDINATE_ARRAY_POINTER_EXT GL_FOG_COORDINATE_ARRAY_STRIDE_EXT
        GL_FOG_COORDINATE_ARRAY_TYPE_EXT GL_FOG_COORDINATE_EXT GL_FOG_COORDINATE_SOURCE_EXT
        GL_FRAGMENT_DEPTH_EXT glFogCoordPointerEXT glFogCoorddEXT glFogCoorddvEXT
        glFogCoordfEXT glFogCoordfvEXT
    """,    "GL_EXT_secondary_color": """
        GL_COLOR_SUM_EXT GL_CURRENT_SECONDARY_COLOR_EXT GL_SECONDARY_COLOR_ARRAY_EXT
        GL_SECONDARY_COLOR_ARRAY_POINTER_EXT GL_SECONDARY_COLOR_ARRAY_SIZE_EXT
        GL_SECONDARY_COLOR_ARRAY_STRIDE_EXT GL_SECONDARY_COLOR_ARRAY_TYPE_EXT
        glSecondaryColor3bEXT glSecondaryColor3bvEXT glSecondaryColor3dEXT
        glSecondaryColor3dvEXT glSecondaryColor3fEXT glSecondaryColor3fvEXT
        glSecondaryColor3iEXT glSecondaryColor3ivEXT glSecondaryColor3sEXT
        glSecondaryColor3svEXT glSecondaryColor3ubEXT glSecondaryColor3ubvEXT
        glSecondaryColor3uiEXT glSecondaryColor3uivEXT glSecondaryColor3usEXT
        glSecondaryColor3usvEXT glSecondaryColorPointerEXT
    """,
    "GL_EXT_compiled_vertex_array": """
        GL_ARRAY_ELEMENT_LOCK_COUNT_EXT GL_ARRAY_ELEMENT_LOCK_FIRST_EXT glLockArraysEXT glUnlockArraysEXT
    """,
    "GL_ARB_window_pos": """
        glWindowPos2dARB glWindowPos2dvARB glWindowPos2fARB glWindowPos2fvARB glWindowPos2iARB
        glWindowPos2ivARB glWindowPos2sARB glWindowPos2svARB glWindowPos3dARB glWindowPos3dvARB
        glWindowPos3fARB glWindowPos3fvARB glWindowPos3iARB glWindowPos3ivARB glWindowPos3sARB
        glWindowPos3svARB
    """,
    "GL_ARB_vertex_array_object": """
        GL_VERTEX_ARRAY_BINDING glBindVertexArray glDeleteVertexArrays glGenVertexArrays glIsVertexArray
    """,
    "GL_EXT_stencil_wrap": """
        GL_DECR_WRAP_EXT GL_INCR_WRAP_EXT
    """,
    "GL_EXT_blend_color": """
        GL_BLEND_COLOR_EXT GL_CONSTANT_ALPHA_EXT GL_CONSTANT_COLOR_EXT
        GL_ONE_MINUS_CONSTANT_ALPHA_EXT GL_ONE_MINUS_CONSTANT_COLOR_EXT glBlendColorEXT
    """,
    "GL_EXT_blend_minmax": """
        GL_BLEND_EQUATION_EXT GL_FUNC_ADD_EXT GL_MAX_EXT GL_MIN_EXT glBlendEquationEXT
    """,
    "GL_EXT_blend_subtract": """
        GL_FUNC_REVERSE_SUBTRACT_EXT GL_FUNC_SUBTRACT_EXT
    """,
    "GL_EXT_blend_func_separate": """
        GL_BLEND_DST_ALPHA_EXT GL_BLEND_DST_RGB_EXT GL_BLEND_SRC_ALPHA_EXT GL_BLEND_SRC_RGB_EXT
        glBlendFuncSeparateEXT
    """,
    "GL_EXT_multi_draw_arrays": """
        glMultiDrawArraysEXT glMultiDrawElementsEXT
    """,
    "GL_ARB_draw_buffers": """
        GL_DRAW_BUFFER0_ARB GL_DRAW_BUFFER10_ARB GL_DRAW_BUFFER11_ARB GL_DRAW_BUFFER12_ARB
        GL_DRAW_BUFFER13_ARB GL_DRAW_BUFFER14_ARB GL_DRAW_BUFFER15_ARB GL_DRAW_BUFFER1_ARB
        GL_DRAW_BUFFER2_ARB GL_DRAW_BUFFER3_ARB GL_DRAW_BUFFER4_ARB GL_DRAW_BUFFER5_ARB
        GL_DRAW_BUFFER6_ARB GL_DRAW_BUFFER7_ARB GL_DRAW_BUFFER8_ARB GL_DRAW_BUFFER9_ARB
        GL_MAX_DRAW_BUFFERS_ARB glDrawBuffersARB
    """,
    "GL_EXT_blend_equation_separate": """
        GL_BLEND_EQUATION_ALPHA_EXT GL_BLEND_EQUATION_RGB_EXT glBlendEquationSeparateEXT
    """,
    "GL_ARB_multisample": """
        GL_MULTISAMPLE_ARB GL_MULTISAMPLE_BIT_ARB GL_SAMPLES_ARB GL_SAMPLE_ALPHA_TO_COVERAGE_ARB
        GL_SAMPLE_ALPHA_TO_ONE_ARB GL_SAMPLE_BUFFERS_ARB GL_SAMPLE_COVERAGE_ARB
        GL_SAMPLE_COVERAGE_INVERT_ARB GL_SAMPLE_COVERAGE_VALUE_ARB glSampleCoverageARB
    """,
    "GL_EXT_separate_specular_color": """
        GL_LIGHT_MODEL_COLOR_CONTROL_EXT GL_SEPARATE_SPECULAR_COLOR_EXT GL_SINGLE_COLOR_EXT
    """,
}

# what glenv emulates, each through the core entry points its suffixed names resolve to
EMULATED = frozenset({
    "GL_ARB_multitexture", "GL_ARB_texture_cube_map", "GL_EXT_texture_env_add", "GL_ARB_texture_env_add",
    "GL_ARB_texture_env_combine", "GL_EXT_texture_env_combine", "GL_ARB_texture_env_crossbar",
    "GL_ARB_texture_env_dot3", "GL_ARB_texture_mirrored_repeat", "GL_SGIS_generate_mipmap",
    "GL_ARB_vertex_buffer_object", "GL_EXT_texture_filter_anisotropic", "GL_EXT_bgra", "GL_EXT_texture3D",
    "GL_EXT_texture_object", "GL_EXT_rescale_normal", "GL_SGIS_texture_lod", "GL_EXT_texture_lod_bias",
    "GL_SGIS_texture_edge_clamp", "GL_ARB_texture_border_clamp", "GL_EXT_draw_range_elements",
    "GL_ARB_transpose_matrix", "GL_EXT_fog_coord", "GL_ARB_point_parameters", "GL_EXT_point_parameters",
    "GL_ARB_point_sprite", "GL_ARB_shader_objects", "GL_ARB_vertex_shader", "GL_ARB_fragment_shader",
    "GL_EXT_secondary_color", "GL_EXT_blend_color", "GL_EXT_blend_minmax", "GL_EXT_blend_subtract",
    "GL_EXT_blend_func_separate", "GL_EXT_multi_draw_arrays", "GL_ARB_draw_buffers", "GL_EXT_blend_equation_separate",
    "GL_ARB_multisample", "GL_EXT_separate_specular_color", "GL_EXT_compiled_vertex_array", "GL_ARB_window_pos",
    "GL_EXT_stencil_wrap", "GL_ARB_vertex_array_object",
})
# the others, by the feature a program using them misses
MISSING = {
}
# suffixed names whose core spelling differs by more than the suffix
RENAMED = {"GL_TEXTURE_1D_BINDING_EXT": "GL_TEXTURE_BINDING_1D", "GL_TEXTURE_2D_BINDING_EXT": "GL_TEXTURE_BINDING_2D",
           "GL_TEXTURE_3D_BINDING_EXT": "GL_TEXTURE_BINDING_3D",
           "GL_DISTANCE_ATTENUATION_EXT": "GL_POINT_DISTANCE_ATTENUATION"}

# core version -> the entry points PyOpenGL's VERSION module of it defines
VERSIONS = {
    "GL_1_0": """
        glAccum glAlphaFunc glBegin glBitmap glBlendFunc glCallList glCallLists glClear
        glClearAccum glClearColor glClearDepth glClearIndex glClearStencil glClipPlane
        glColor3b glColor3bv glColor3d glColor3dv glColor3f glColor3fv glColor3i glColor3iv
        glColor3s glColor3sv glColor3ub glColor3ubv glColor3ui glColor3uiv glColor3us
        glColor3usv glColor4b glColor4bv glColor4d glColor4dv glColor4f glColor4fv glColor4i
        glColor4iv glColor4s glColor4sv glColor4ub glColor4ubv glColor4ui glColor4uiv
        glColor4us glColor4usv glColorMask glColorMaterial glCopyPixels glCullFace
        glDeleteLists glDepthFunc glDepthMask glDepthRange glDisable glDrawBuffer
        glDrawPixels glEdgeFlag glEdgeFlagv glEnable glEnd glEndList glEvalCoord1d
        glEvalCoord1dv glEvalCoord1f glEvalCoord1fv glEvalCoord2d glEvalCoord2dv
        glEvalCoord2f glEvalCoord2fv glEvalMesh1 glEvalMesh2 glEvalPoint1 glEvalPoint2
        glFeedbackBuffer glFinish glFlush glFogf glFogfv glFogi glFogiv glFrontFace
        glFrustum glGenLists glGetBooleanv glGetClipPlane glGetDoublev glGetError
        glGetFloatv glGetIntegerv glGetLightfv glGetLightiv glGetMapdv glGetMapfv glGetMapiv
        glGetMaterialfv glGetMaterialiv glGetPixelMapfv glGetPixelMapuiv glGetPixelMapusv
        glGetPolygonStipple glGetString glGetTexEnvfv glGetTexEnviv glGetTexGendv
        glGetTexGenfv glGetTexGeniv glGetTexImage glGetTexLevelParameterfv
        glGetTexLevelParameteriv glGetTexParameterfv glGetTexParameteriv glHint glIndexMask
        glIndexd glIndexdv glIndexf glIndexfv glIndexi glIndexiv glIndexs glIndexsv
        glIsEnabled glIsList glLightModelf glLightModelfv glLightModeli glLightModeliv
        glLightf glLightfv glLighti glLightiv glLineStipple glLineWidth glListBase
        glLoadIdentity glLoadMatrixd glLoadMatrixf glLoadName glLogicOp glMap1d glMap1f
        glMap2d glMap2f glMapGrid1d glMapGrid1f glMapGrid2d glMapGrid2f glMaterialf
        glMaterialfv glMateriali glMaterialiv glMatrixMode glMultMatrixd glMultMatrixf
        glNewList glNormal3b glNormal3bv glNormal3d glNormal3dv glNormal3f glNormal3fv
        glNormal3i glNormal3iv glNormal3s glNormal3sv glOrtho glPassThrough glPixelMapfv
        glPixelMapuiv glPixelMapusv glPixelStoref glPixelStorei glPixelTransferf
        glPixelTransferi glPixelZoom glPointSize glPolygonMode glPolygonStipple glPopAttrib
        glPopMatrix glPopName glPushAttrib glPushMatrix glPushName glRasterPos2d
        glRasterPos2dv glRasterPos2f glRasterPos2fv glRasterPos2i glRasterPos2iv
        glRasterPos2s glRasterPos2sv glRasterPos3d glRasterPos3dv glRasterPos3f
        glRasterPos3fv glRasterPos3i glRasterPos3iv glRasterPos3s glRasterPos3sv
        glRasterPos4d glRasterPos4dv glRasterPos4f glRasterPos4fv glRasterPos4i
        glRasterPos4iv glRasterPos4s glRasterPos4sv glReadBuffer glReadPixels glRectd
        glRectdv glRectf glRectfv glRecti glRectiv glRects glRectsv glRenderMode glRotated
        glRotatef glScaled glScalef glScissor glSelectBuffer glShadeModel glStencilFunc
        glStencilMask glStencilOp glTexCoord1d glTexCoord1dv glTexCoord1f glTexCoord1fv
        glTexCoord1i glTexCoord1iv glTexCoord1s glTexCoord1sv glTexCoord2d glTexCoord2dv
        glTexCoord2f glTexCoord2fv glTexCoord2i glTexCoord2iv glTexCoord2s glTexCoord2sv
        glTexCoord3d glTexCoord3dv glTexCoord3f glTexCoord3fv glTexCoord3i glTexCoord3iv
        glTexCoord3s glTexCoord3sv glTexCoord4d glTexCoord4dv glTexCoord4f glTexCoord4fv
        glTexCoord4i glTexCoord4iv glTexCoord4s glTexCoord4sv glTexEnvf glTexEnvfv glTexEnvi
        glTexEnviv glTexGend glTexGendv glTexGenf glTexGenfv glTexGeni glTexGeniv
        glTexImage1D glTexImage2D glTexParameterf glTexParameterfv glTexParameteri
        glTexParameteriv glTranslated glTranslatef glVertex2d glVertex2dv glVertex2f
        glVertex2fv glVertex2i glVertex2iv glVertex2s glVertex2sv glVertex3d glVertex3dv
        glVertex3f glVertex3fv glVertex3i glVertex3iv glVertex3s glVertex3sv glVertex4d
        glVertex4dv glVertex4f glVertex4fv glVertex4i glVertex4iv glVertex4s glVertex4sv
        glViewport
    """,
    "GL_1_1": """
        glAreTexturesResident glArrayElement glBindTexture glColorPointer glCopyTexImage1D
        glCopyTexImage2D glCopyTexSubImage1D glCopyTexSubImage2D glDeleteTextures
        glDisableClientState glDrawArrays glDrawElements glEdgeFlagPointer
        glEnableClientState glGenTextures glGetPointerv glIndexPointer glIndexub glIndexubv
        glInterleavedArrays glIsTexture glNormalPointer glPolygonOffset glPopClientAttrib
        glPrioritizeTextures glPushClientAttrib glTexCoordPointer glTexSubImage1D
        glTexSubImage2D glVertexPointer
    """,
    "GL_1_2": """
        glCopyTexSubImage3D glDrawRangeElements glTexImage3D glTexSubImage3D
    """,
    "GL_1_3": """
        glActiveTexture glClientActiveTexture glCompressedTexImage1D glCompressedTexImage2D
        glCompressedTexImage3D glCompressedTexSubImage1D glCompressedTexSubImage2D
        glCompressedTexSubImage3D glGetCompressedTexImage glLoadTransposeMatrixd
        glLoadTransposeMatrixf glMultTransposeMatrixd glMultTransposeMatrixf
        glMultiTexCoord1d glMultiTexCoord1dv glMultiTexCoord1f glMultiTexCoord1fv
        glMultiTexCoord1i glMultiTexCoord1iv glMultiTexCoord1s glMultiTexCoord1sv
        glMultiTexCoord2d glMultiTexCoord2dv glMultiTexCoord2f glMultiTexCoord2fv
        glMultiTexCoord2i glMultiTexCoord2iv glMultiTexCoord2s glMultiTexCoord2sv
        glMultiTexCoord3d glMultiTexCoord3dv glMultiTexCoord3f glMultiTexCoord3fv
        glMultiTexCoord3i glMultiTexCoord3iv glMultiTexCoord3s glMultiTexCoord3sv
        glMultiTexCoord4d glMultiTexCoord4dv glMultiTexCoord4f glMultiTexCoord4fv
        glMultiTexCoord4i glMultiTexCoord4iv glMultiTexCoord4s glMultiTexCoord4sv
        glSampleCoverage
    """,
    "GL_1_4": """
        glBlendColor glBlendEquation glBlendFuncSeparate glFogCoordPointer glFogCoordd
        glFogCoorddv glFogCoordf glFogCoordfv glMultiDrawArrays glMultiDrawElements
        glPointParameterf glPointParameterfv glPointParameteri glPointParameteriv
        glSecondaryColor3b glSecondaryColor3bv glSecondaryColor3d glSecondaryColor3dv
        glSecondaryColor3f glSecondaryColor3fv glSecondaryColor3i glSecondaryColor3iv
        glSecondaryColor3s glSecondaryColor3sv glSecondaryColor3ub glSecondaryColor3ubv
        glSecondaryColor3ui glSecondaryColor3uiv glSecondaryColor3us glSecondaryColor3usv
        glSecondaryColorPointer glWindowPos2d glWindowPos2dv glWindowPos2f glWindowPos2fv
        glWindowPos2i glWindowPos2iv glWindowPos2s glWindowPos2sv glWindowPos3d
        glWindowPos3dv glWindowPos3f glWindowPos3fv glWindowPos3i glWindowPos3iv
        glWindowPos3s glWindowPos3sv
    """,
    "GL_1_5": """
        glBeginQuery glBindBuffer glBufferData glBufferSubData glDeleteBuffers
        glDeleteQueries glEndQuery glGenBuffers glGenQueries glGetBufferParameteriv
        glGetBufferPointerv glGetBufferSubData glGetQueryObjectiv glGetQueryObjectuiv
        glGetQueryiv glIsBuffer glIsQuery glMapBuffer glUnmapBuffer
    """,
    "GL_2_0": """
        glAttachShader glBindAttribLocation glBlendEquationSeparate glCompileShader
        glCreateProgram glCreateShader glDeleteProgram glDeleteShader glDetachShader
        glDisableVertexAttribArray glDrawBuffers glEnableVertexAttribArray glGetActiveAttrib
        glGetActiveUniform glGetAttachedShaders glGetAttribLocation glGetProgramInfoLog
        glGetProgramiv glGetShaderInfoLog glGetShaderSource glGetShaderiv
        glGetUniformLocation glGetUniformfv glGetUniformiv glGetVertexAttribPointerv
        glGetVertexAttribdv glGetVertexAttribfv glGetVertexAttribiv glIsProgram glIsShader
        glLinkProgram glShaderSource glStencilFuncSeparate glStencilMaskSeparate
        glStencilOpSeparate glUniform1f glUniform1fv glUniform1i glUniform1iv glUniform2f
        glUniform2fv glUniform2i glUniform2iv glUniform3f glUniform3fv glUniform3i
        glUniform3iv glUniform4f glUniform4fv glUniform4i glUniform4iv glUniformMatrix2fv
        glUniformMatrix3fv glUniformMatrix4fv glUseProgram glValidateProgram
        glVertexAttrib1d glVertexAttrib1dv glVertexAttrib1f glVertexAttrib1fv
        glVertexAttrib1s glVertexAttrib1sv glVertexAttrib2d glVertexAttrib2dv
        glVertexAttrib2f glVertexAttrib2fv glVertexAttrib2s glVertexAttrib2sv
        glVertexAttrib3d glVertexAttrib3dv glVertexAttrib3f glVertexAttrib3fv
        glVertexAttrib3s glVertexAttrib3sv glVertexAttrib4Nbv glVertexAttrib4Niv
        glVertexAttrib4Nsv glVertexAttrib4Nub glVertexAttrib4Nubv glVertexAttrib4Nuiv
        glVertexAttrib4Nusv glVertexAttrib4bv glVertexAttrib4d glVertexAttrib4dv
        glVertexAttrib4f glVertexAttrib4fv glVertexAttrib4iv glVertexAttrib4s
        glVertexAttrib4sv glVertexAttrib4ubv glVertexAttrib4uiv glVertexAttrib4usv
        glVertexAttribPointer
    """,
}
VERSION = (2, 0)  # the GL version glenv reports (glGetString(GL_VERSION)): every 2.0 entry point exists

_SUFFIX = re.compile(r"_?(ARB|EXT|SGIS)$")


def extension_string():
    """glGetString(GL_EXTENSIONS): the emulated extensions, space-separated."""
    return " ".join(sorted(EMULATED)).encode()


def _init_name(extension):
    family, _, short = extension[3:].partition("_")
    return "glInit" + "".join(part[:1].upper() + part[1:] for part in short.split("_")) + family


def _resolve(api, name):
    """The glenv.gl object a PyOpenGL name stands for, or None (glenv's own names only, not
    the null functions gl_extras adds)."""
    own = vars(api)
    for candidate in (name, RENAMED.get(name), _SUFFIX.sub("", name)):
        value = own.get(candidate) if candidate else None
        if value is not None and not isinstance(value, types.ModuleType):
            return value
    return None


def _module(name, namespace, doc):
    module = types.ModuleType(name, doc)
    module.__dict__.update(namespace)
    module.__all__ = sorted(namespace)
    return module


def extension_namespace(api, extension):
    """The names of PyOpenGL's module for `extension`, taken from `api` (glenv.gl)."""
    emulated = extension in EMULATED
    feature = MISSING.get(extension, extension)
    namespace = {}
    for name in EXTENSIONS[extension].split():
        value = _resolve(api, name) if emulated or not name.startswith("gl") else None
        if value is None and name.startswith("gl"):
            value = NullFunction(name, feature)
        if value is not None:
            namespace[name] = value
    namespace[_init_name(extension)] = lambda: emulated
    return namespace


def version_namespace(api, version):
    """PyOpenGL's VERSION.GL_x_y: every GL constant, and that version's entry points (null
    where glenv does not emulate one)."""
    major, minor = int(version[3]), int(version[5])
    namespace = {name: value for name, value in vars(api).items() if name.startswith("GL_")}
    for name in VERSIONS[version].split():
        namespace[name] = _resolve(api, name) or NullFunction(name, f"GL {major}.{minor} {name}")
    supported = (major, minor) <= VERSION
    namespace[f"glInitGl{major}{minor}VERSION"] = lambda: supported
    return namespace


def install(package, api):
    """Make the submodules of `package` (glenv.gl.ARB, .EXT, .SGIS or .VERSION) from the tables."""
    family = package.rsplit(".", 1)[1]
    module = sys.modules[package]
    if family == "VERSION":
        made = {version: version_namespace(api, version) for version in VERSIONS}
    else:
        made = {extension[4 + len(family):]: extension_namespace(api, extension)
                for extension in EXTENSIONS if extension.startswith(f"GL_{family}_")}
    for short, namespace in made.items():
        child = _module(f"{package}.{short}", namespace, f"PyOpenGL's OpenGL.GL.{family}.{short}, in glenv")
        sys.modules[child.__name__] = child
        setattr(module, short, child)


# -- the rest of PyOpenGL's modules, from glenv/data (tools/pyopengl_names.py writes it) -------
_FAMILIES = {"DFX": "3DFX"}  # PyOpenGL's package names that are not the GL one (GL_3DFX_tbuffer)
_DATA = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "data")


@functools.cache
def pyopengl_names(part):
    """glenv/data/pyopengl_<part>.json.gz: part "gl" is OpenGL.GL's namespace, "extensions"
    every OpenGL.GL.<FAMILY>.<name> module (the formats: tools/pyopengl_names.py)."""
    import json
    import zlib  # not gzip: its import costs more than this file's reading

    with open(os.path.join(_DATA, f"pyopengl_{part}.json.gz"), "rb") as f:
        return json.loads(zlib.decompress(f.read(), 16 + zlib.MAX_WBITS))


def gl_extras(own):
    """The names of PyOpenGL's OpenGL.GL missing from `own` (glenv.gl's globals): a null
    function naming its GL version (or extension) for each function, PyOpenGL's value for each
    constant."""
    data = pyopengl_names("gl")
    extras = {name: value for name, value in data["constants"].items() if name not in own}
    for feature, names in data["functions"].items():
        for name in names.split():
            if name not in own:
                available = _available(name)
                extras[name] = NullFunction(name, feature) if available is None else _init_function(name, available)
    return extras


_VERSION_INIT = re.compile(r"glInitGl(\d)(\d)VERSION$")
_EXTENSION_INIT = re.compile(r"glInit\w+[A-Z0-9]{2,}$")  # glInitImagingARB (not glInitNames)


def _available(name):
    """For a glInit…() name: whether glenv has that version or extension; None for any other."""
    version = _VERSION_INIT.match(name)
    if version:
        return (int(version[1]), int(version[2])) <= VERSION
    if _EXTENSION_INIT.match(name):
        return name in _emulated_inits()
    return None


@functools.cache
def _emulated_inits():
    return frozenset(_init_name(extension) for extension in EMULATED)


def _init_function(name, available):
    def init():
        return available
    init.__name__ = init.__qualname__ = name
    return init


def _constant(name):
    constants = pyopengl_names("gl")["constants"]
    return constants[name] if name in constants else pyopengl_names("extensions")["constants"][name]


def data_namespace(api, family, short):
    """PyOpenGL's OpenGL.GL.<family>.<short> from the recorded names, or None if PyOpenGL has no
    such module: for a VERSION module glenv's entry points where it has them (null otherwise)
    and glInit…() whether glenv's version reaches it; for an extension, null functions and
    glInit…() False."""
    names = pyopengl_names("extensions")["modules"].get(f"{family}.{short}")
    if names is None:
        return None
    if family == "VERSION":
        major, minor = (int(part) for part in short.split("_")[1:3])
        feature, supported = f"GL {major}.{minor}", (major, minor) <= VERSION
    else:
        feature, supported = f"GL_{_FAMILIES.get(family, family)}_{short}", False
    namespace = {}
    for name in names.split():
        if name.startswith("GL_"):
            namespace[name] = _constant(name)
        elif _available(name) is not None:
            namespace[name] = _init_function(name, supported)
        else:
            value = _resolve(api, name) if family == "VERSION" else None
            namespace[name] = value if value is not None else NullFunction(name, feature)
    return namespace


def helper_namespace(api, short):
    """The gl/GL_ names of PyOpenGL's helper module OpenGL.GL.<short> (framebufferobjects,
    images, pointers…): glenv.gl's where it has them (its null functions included), else
    PyOpenGL's constants and null functions naming the module."""
    namespace = {}
    for name in pyopengl_names("extensions")["modules"][f"GL.{short}"].split():
        available = _available(name)
        value = getattr(api, name, None) if available is None else _init_function(name, available)
        if value is None:
            value = _constant(name) if name.startswith("GL_") else NullFunction(name, f"OpenGL.GL.{short}")
        namespace[name] = value
    return namespace


class _Finder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """glenv.gl.<FAMILY> and glenv.gl.<FAMILY>.<name> for the modules PyOpenGL has and the
    tables above do not (asked last, after the ARB/EXT/SGIS/VERSION packages' own)."""
    prefix = __name__.rsplit(".", 1)[0] + "."  # "glenv.gl."

    def find_spec(self, fullname, path=None, target=None):
        if not fullname.startswith(self.prefix):
            return None
        parts = fullname[len(self.prefix):].split(".")
        if len(parts) == 1:
            if parts[0].startswith("_"):
                return None
            modules = pyopengl_names("extensions")["modules"]
            if f"GL.{parts[0]}" in modules:  # OpenGL.GL.framebufferobjects and the like
                return importlib.util.spec_from_loader(fullname, self, is_package=False)
            if not any(m.startswith(parts[0] + ".") for m in modules):
                return None
            return importlib.util.spec_from_loader(fullname, self, is_package=True)
        if len(parts) == 2 and f"{parts[0]}.{parts[1]}" in pyopengl_names("extensions")["modules"]:
            return importlib.util.spec_from_loader(fullname, self, is_package=False)
        return None

    def create_module(self, spec):
        parts = spec.name[len(self.prefix):].split(".")
        api = sys.modules[self.prefix[:-1]]
        if len(parts) == 1 and spec.submodule_search_locations is None:
            return _module(spec.name, helper_namespace(api, parts[0]), f"PyOpenGL's OpenGL.GL.{parts[0]}'s GL names, "
                           "in glenv")
        if len(parts) == 1:
            module = types.ModuleType(spec.name, f"PyOpenGL's OpenGL.GL.{parts[0]}, in glenv")
            module.__path__ = []
            return module
        return _module(spec.name, data_namespace(api, *parts), f"PyOpenGL's OpenGL.GL.{parts[0]}.{parts[1]}, "
                       "in glenv (not emulated)")

    def exec_module(self, module):
        pass  # made whole by create_module


if not any(isinstance(finder, _Finder) for finder in sys.meta_path):
    sys.meta_path.append(_Finder())
