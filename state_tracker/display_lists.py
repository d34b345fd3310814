# Which tracked commands Mesa 22.3 executes at once while a display list is compiled
# (read by gen_state.py). Every other tracked command (and every gl.xml alias of one) is
# compiled: its tracking entry records the call into the list (display_lists.cpp) and
# applies it only in GL_COMPILE_AND_EXECUTE.
#
# Mesa's save table starts as a copy of the execute table and gets a save_ function for
# the commands it compiles (dlist.c, _mesa_initialize_save_table); the others execute
# immediately. The spec's "Commands Not Usable in Display Lists" is close, but Mesa's
# choices are what count: StateDisplayLists.EveryTrackedCommandIsClassifiedAsMesaDoes
# (tests/state/display_lists_test.cpp) compiles every tracked command with GL_COMPILE in
# OSMesa and fails when this set is wrong, either way.
EXECUTED_AT_ONCE = {
    # The list commands themselves (glCallList, glCallLists and glListBase are compiled).
    'glNewList', 'glEndList', 'glDeleteLists',
    # Client state and pixel store (the spec's list).
    'glPushClientAttrib', 'glPopClientAttrib', 'glPixelStorei', 'glPixelStoref', 'glClientActiveTexture',
    # Buffer objects.
    'glBindBufferBase', 'glBindBufferRange', 'glBindBuffer', 'glGenBuffers', 'glCreateBuffers', 'glDeleteBuffers',
    'glBufferData', 'glNamedBufferData', 'glBufferStorage', 'glNamedBufferStorage', 'glMapBuffer',
    'glMapNamedBuffer', 'glMapBufferRange', 'glMapNamedBufferRange', 'glUnmapBuffer', 'glUnmapNamedBuffer',
    # Texture names, ARB_direct_state_access parameters, immutable storage, views.
    'glGenTextures', 'glCreateTextures', 'glDeleteTextures',
    'glTextureParameterf', 'glTextureParameteri', 'glTextureParameterfv', 'glTextureParameteriv',
    'glTextureParameterIiv', 'glTextureParameterIuiv',
    'glTexStorage1D', 'glTextureStorage1D', 'glTexStorage2D', 'glTextureStorage2D', 'glTexStorage3D',
    'glTextureStorage3D', 'glTexStorage2DMultisample', 'glTextureStorage2DMultisample',
    'glTexStorage3DMultisample', 'glTextureStorage3DMultisample', 'glTexImage2DMultisample',
    'glTexImage3DMultisample', 'glTextureView', 'glGenerateMipmap', 'glGenerateTextureMipmap',
    # Framebuffer and renderbuffer objects.
    'glBindRenderbuffer', 'glBindFramebuffer', 'glCreateFramebuffers', 'glCreateRenderbuffers',
    'glDeleteFramebuffers', 'glDeleteRenderbuffers', 'glFramebufferParameteri', 'glNamedFramebufferParameteri',
    'glRenderbufferStorage', 'glRenderbufferStorageMultisample', 'glNamedRenderbufferStorage',
    'glNamedRenderbufferStorageMultisample', 'glNamedFramebufferDrawBuffer', 'glNamedFramebufferDrawBuffers',
    'glNamedFramebufferReadBuffer', 'glFramebufferTexture', 'glFramebufferTextureLayer', 'glFramebufferTexture1D',
    'glFramebufferTexture2D', 'glFramebufferTexture3D', 'glFramebufferRenderbuffer', 'glNamedFramebufferTexture',
    'glNamedFramebufferTextureLayer', 'glNamedFramebufferRenderbuffer',
    # Vertex array objects and their arrays (client state).
    'glBindVertexArray', 'glGenVertexArrays', 'glCreateVertexArrays', 'glDeleteVertexArrays',
    'glEnableVertexAttribArray', 'glEnableVertexArrayAttrib', 'glDisableVertexAttribArray',
    'glDisableVertexArrayAttrib', 'glVertexAttribPointer', 'glVertexAttribIPointer', 'glVertexAttribLPointer',
    'glVertexAttribFormat', 'glVertexArrayAttribFormat', 'glVertexAttribIFormat', 'glVertexArrayAttribIFormat',
    'glVertexAttribLFormat', 'glVertexArrayAttribLFormat', 'glVertexAttribBinding', 'glVertexArrayAttribBinding',
    'glVertexBindingDivisor', 'glVertexArrayBindingDivisor', 'glBindVertexBuffer',
    'glVertexArrayVertexBuffer', 'glBindVertexBuffers', 'glVertexArrayVertexBuffers', 'glVertexArrayElementBuffer',
    # Selection and feedback buffers (glRenderMode returns: never compiled).
    'glSelectBuffer', 'glFeedbackBuffer',
    # ES and GL 4.x commands dlist.c has no save_ function for.
    'glDepthRangef', 'glClearDepthf', 'glMinSampleShading', 'glSampleMaski', 'glPrimitiveRestartIndex',
    'glBindImageTexture',
    # Program pipelines.
    'glBindProgramPipeline',
    # The multi-binds, glBindTextureUnit and these deletes (no save_ function in dlist.c).
    'glBindTextures', 'glBindTextureUnit', 'glBindSamplers', 'glDeleteSamplers', 'glBindImageTextures',
    'glBindBuffersBase', 'glBindBuffersRange', 'glDeleteProgramPipelines', 'glDeleteTransformFeedbacks',
    # The legacy client arrays (client state; the patterns below too).
    'glInterleavedArrays',
}
# Families of client state commands, whichever forms the tracker follows.
EXECUTED_AT_ONCE_PATTERNS = [
    r'gl(Enable|Disable)ClientState\w*$',
    r'gl(Vertex|Normal|Color|SecondaryColor|FogCoord|Index|EdgeFlag|TexCoord|MultiTexCoord)Pointer\w*$',
]

# Compiled by Mesa, but executed otherwise than their call: the tracker records them as not
# followed (calling the list makes it lose its state, so the send SPU forwards queries).
#   glClearIndex: dlist.c stores the float and executes ClearIndex((GLfloat) n[1].ui), the
#   float's bits read as an integer.
NOT_FOLLOWED_IN_LISTS = {'glClearIndex'}

# Compiled by Mesa as another command: the list records that command (the packer's
# pack_<command>, arguments given from the call's, {0} the first): dlist.c's save_Fogi is
# save_Fogiv of {param, 0, 0, 0} (GL_FOG_COLOR: INT_TO_FLOAT of -1 is about -0, not -1), and
# save_TexParameter{f,i} store glTexParameterfv's four floats (the integer converted to
# float, then zeros), so in a list glTexParameteri takes the vector pnames
# (GL_TEXTURE_BORDER_COLOR) and converts integers through float. save_TexParameteriv does
# the same with params[0] alone: a listed GL_TEXTURE_SWIZZLE_RGBA {r, g, b, a} sets
# {r, GL_ZERO, GL_ZERO, GL_ZERO} (so an invalid g, b or a is no error there: random
# differential seed 48104), a listed integer border color is {float(r), 0, 0, 0} unscaled.
RECORDED_AS = {
    'glFogi': ('glFogiv', '{0}, std::array<GLint, 4>{{{1}, 0, 0, 0}}.data()'),
    'glTexParameterf': ('glTexParameterfv', '{0}, {1}, std::array<GLfloat, 4>{{{2}, 0, 0, 0}}.data()'),
    'glTexParameteri': ('glTexParameterfv', '{0}, {1}, std::array<GLfloat, 4>{{GLfloat({2}), 0, 0, 0}}.data()'),
    'glTexParameteriv': ('glTexParameterfv', '{0}, {1}, std::array<GLfloat, 4>{{GLfloat({2}[0]), 0, 0, 0}}.data()'),
    # save_PointParameteriv: {params[0], 0, 0} for every pname (executed: three values for
    # GL_POINT_DISTANCE_ATTENUATION).
    'glPointParameteriv': ('glPointParameterfv', '{0}, std::array<GLfloat, 3>{{GLfloat({1}[0]), 0, 0}}.data()'),
}

# Compiled by Mesa, but executed at once when this condition on the arguments holds (Mesa
# raises the error while compiling and records nothing): vbo's save functions check the
# generic attribute index against VERT_ATTRIB_GENERIC_MAX (16).
EXECUTED_AT_ONCE_IF = {
    'glVertexAttrib1f': 'GLuint({0}) >= 16u',
    'glVertexAttrib2f': 'GLuint({0}) >= 16u',
    'glVertexAttrib3f': 'GLuint({0}) >= 16u',
    'glVertexAttrib4f': 'GLuint({0}) >= 16u',
    'glVertexAttrib4fv': 'GLuint({0}) >= 16u',
    'glVertexAttrib4d': 'GLuint({0}) >= 16u',
}
# ... and every other form of glVertexAttrib (current_attrib_variants.py).
import current_attrib_variants  # noqa: E402
for _name in current_attrib_variants.vertex_attrib_forms():
    EXECUTED_AT_ONCE_IF.setdefault(_name, 'GLuint({0}) >= 16u')

# Compiled by Mesa; when this condition holds while compiling, what Mesa does is not known
# to the tracker, which loses its state (Context::take_lost_list()): glDrawBuffers of more
# than MAX_DRAW_BUFFERS in GL_COMPILE_AND_EXECUTE raises GL_INVALID_OPERATION, not the
# GL_INVALID_VALUE of the same call outside a list.
LOST_IF = {
    'glDrawBuffers': '{0} > 8',
    # save_Bitmap copies the image: a null bitmap raises GL_OUT_OF_MEMORY, and the call is
    # neither compiled nor executed (tested against OSMesa; a pixel unpack buffer's offset 0
    # too, untested).
    'glBitmap': '{6} == nullptr',
    # save_Map1*/save_Map2* copy the points with the call's strides before any check and
    # record the copy with the target's packed strides: a stride below the components is no
    # error when the list executes (the copy's overlapping points are set), an invalid target
    # records no points (GL_INVALID_VALUE at execution, not GL_INVALID_ENUM).
    'glMap1f': 'evaluator_components({0}) == 0 || {3} < evaluator_components({0})',
    'glMap1d': 'evaluator_components({0}) == 0 || {3} < evaluator_components({0})',
    'glMap2f': 'evaluator_components({0}) == 0 || {3} < evaluator_components({0}) || {7} < evaluator_components({0})',
    'glMap2d': 'evaluator_components({0}) == 0 || {3} < evaluator_components({0}) || {7} < evaluator_components({0})',
}

# Compiled by Mesa and not executed in GL_COMPILE_AND_EXECUTE (dlist.c's save function has
# its execute call commented out): save_ColorMaskIndexed.
NOT_EXECUTED_WHILE_COMPILED = {'glColorMaski'}
