# The GL state the tracker knows, as data. gen_state.py turns it into C++ (storage,
# setters, getters, the diff emitters, the tracking dispatch and the random-call
# generators the tests use). See README.md for the model and how to add an item.
#
# An ITEM is the unit of dirtiness and of emission: the fields one GL call restores
# together (stencil func+ref+mask for a face). A FIELD answers one glGet pname.
# A GROUP collects items so that Diff can skip whole groups. Items marked units="texture"
# exist once per texture image unit and their fields answer for the active unit.
#
# Field types: bool int uint enum float double int64. `norm` marks normalized values (colors,
# depth values): glGetIntegerv maps [-1,1] onto the integer range instead of rounding.
# `clamp` marks colors glGet clamps to [0,1] while color clamping is in effect.
#
# Emit templates: `*` is every component of every field of the item, in order; `&f` is a
# pointer to field f's components; `%unit` the unit index. "enable:GL_X" is glEnable/
# glDisable of that cap; "code:..." is C++ as it stands (values `v`, dispatch `d`).
#
# Setter commands: a C++ body (parameters named as in the signature), using the
# generated set_<field>(...) helpers (which compare, store and mark dirty), is_<list>()
# enum checks and error(GL_...). `gen` describes each parameter for the random tests:
#   enum:LIST  mostly a member of LIST, sometimes any GL enum (to test errors)
#   only:LIST  always a member of LIST (where Mesa's answer to other enums is undefined)
#   Prefixes before the specs: matrix_guard (matrix operations, see glLoadIdentity),
#   inverse_guard (a well-conditioned modelview, see glClipPlane), flush_after (a query into
#   Mesa after the call, see glMaterialfv).
#   int:lo:hi  uint:lo:hi  float:lo:hi  double:lo:hi  bool   name:POOL (objects the test made)
#   any_name:POOL (of any key)  names:POOL (a pointer to 4)  texparam_value / texparam_vector (one or 4
#   values for the previous argument, a glTexParameter pname; RandomArgs::tex_param_value)
#   A|B  either form.  none: the command is left out of the random tests (say why).  fv:N:lo:hi / iv:N:lo:hi / intptrv:N:lo:hi  a pointer to N values (sv, ubv: GLshort, GLubyte).
#   enums:N:LIST  a pointer to N enums, mostly members of LIST.

class F:
    # plain: glGet*v answers it (a per-index field: for index 0); indexed: glGet*i_v and
    # glIsEnabledi answer it per index (only for per-index items, not texture units).
    def __init__(self, pname, type, count=1, default=0, norm=False, clamp=False, id=None, aliases=(),
                 fixed_function_unit=False, plain=True, indexed=False, approx=False, query=None):
        # query: the per-unit query family answering it instead of glGet ('light':
        # glGetLight{f,i}v, the unit being the light).
        self.query = query
        # pname None: storage only, answering no query (a matrix stack's lower levels).
        # approx: float math the tracker redoes as GL does (matrices), equal within rounding.
        self.plain, self.indexed, self.approx = plain, indexed, approx
        # fixed_function_unit: a per-unit field that exists only for the fixed-function
        # texture units (GL_MAX_TEXTURE_UNITS); on other units Mesa reads it as 'zero' or
        # raises GL_INVALID_VALUE ('invalid_value').
        self.fixed_function_unit = fixed_function_unit
        self.pname, self.type, self.count = pname, type, count
        self.default = default if isinstance(default, (list, tuple)) else [default] * count
        assert len(self.default) == count, pname
        self.norm, self.clamp, self.aliases = norm, clamp, list(aliases)
        self.id = id or pname[3:].lower()
        assert pname or (id and not indexed), 'a storage-only field needs an id'


class Item:
    def __init__(self, name, group, fields, emit, units=None, invalidates=None, broadcast=None, manual=False,
                 bitwise=False):
        self.name, self.group, self.fields, self.emit, self.units = name, group, fields, emit, units
        # bitwise: GL stores every value its setters get (the current attributes), so -0
        # after +0 is a change; other setters skip a value equal (==) to the current one,
        # as Mesa's do.
        self.bitwise = bitwise
        # manual: changed in place by hand-written Context code, which calls mark_<name>().
        self.manual = manual
        # invalidates: the item (all units) whose destination value emitting this one changes.
        # broadcast: a template setting every unit from unit 0 (glBlendFunc for all buffers).
        self.invalidates, self.broadcast = invalidates, broadcast


class UnitKind:
    # selects_active: glActiveTexture selects the unit that glGet*v answers for and that
    # emitters select; otherwise glGet*i_v takes the index and glGet*v reads index 0.
    def __init__(self, name, constant, bound, limit, comment, selects_active=False):
        self.name, self.constant, self.bound, self.limit, self.comment = name, constant, bound, limit, comment
        self.selects_active = selects_active


# Per-unit and per-index state: storage bound (at least Mesa llvmpipe's count) and the
# Limits member holding the run-time count. Texture-unit fields answer glGet*v for the
# active unit; the others answer glGet*i_v per index and glGet*v for index 0.
UNIT_KINDS = [
    UnitKind('texture', 'kMaxTextureUnits', 192, 'max_combined_texture_image_units', 'llvmpipe: 192 combined units',
             selects_active=True),
    # Texture matrix stacks: one per texture coordinate set.
    UnitKind('texture_coord', 'kMaxTextureCoords', 8, 'max_texture_coords', 'GL_MAX_TEXTURE_COORDS, llvmpipe: 8',
             selects_active=True),
    UnitKind('program_matrix', 'kMaxProgramMatrices', 8, 'max_program_matrices',
             'GL_MAX_PROGRAM_MATRICES_ARB, llvmpipe: 8'),
    UnitKind('light', 'kMaxLights', 8, 'max_lights', 'GL_MAX_LIGHTS, llvmpipe: 8'),
    UnitKind('draw_buffer', 'kMaxDrawBuffers', 8, 'max_draw_buffers', 'GL_MAX_DRAW_BUFFERS, llvmpipe: 8'),
    UnitKind('viewport', 'kMaxViewports', 16, 'max_viewports', 'GL_MAX_VIEWPORTS, llvmpipe: 16'),
    UnitKind('uniform_buffer', 'kMaxUniformBufferBindings', 96, 'max_uniform_buffer_bindings',
             'GL_MAX_UNIFORM_BUFFER_BINDINGS, llvmpipe: 90'),
    UnitKind('shader_storage_buffer', 'kMaxShaderStorageBufferBindings', 96, 'max_shader_storage_buffer_bindings',
             'GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS, llvmpipe: 80'),
    UnitKind('atomic_counter_buffer', 'kMaxAtomicCounterBufferBindings', 16, 'max_atomic_counter_buffer_bindings',
             'GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS, llvmpipe: 16'),
    UnitKind('transform_feedback_buffer', 'kMaxTransformFeedbackBuffers', 4, 'max_transform_feedback_buffers',
             'GL_MAX_TRANSFORM_FEEDBACK_BUFFERS, llvmpipe: 4'),
    UnitKind('sample_mask', 'kMaxSampleMaskWords', 4, 'max_sample_mask_words', 'GL_MAX_SAMPLE_MASK_WORDS, llvmpipe: 1'),
    # Materials: unit 0 is GL_FRONT, 1 GL_BACK (answered by glGetMaterial{f,i}v).
    UnitKind('material_face', 'kMaterialFaces', 2, 'material_faces', 'front and back'),
    UnitKind('clip_plane', 'kMaxClipPlanes', 8, 'max_clip_planes', 'GL_MAX_CLIP_PLANES, llvmpipe: 8'),
    UnitKind('vertex_attrib', 'kMaxVertexAttribs', 16, 'max_vertex_attribs', 'GL_MAX_VERTEX_ATTRIBS, llvmpipe: 16'),
    UnitKind('image_unit', 'kMaxImageUnits', 192, 'max_image_units', 'GL_MAX_IMAGE_UNITS, llvmpipe: 192'),
]


class Cmd:
    # child_first: the tracking entry calls the child (the real GL) first and the setter
    # after it, for commands whose outputs the setter reads (names glGenTextures returns).
    # returns: the command's C return type; the child is called first and its result
    # returned (glMapBuffer's pointer, glUnmapBuffer's status).
    def __init__(self, name, params, gen, body, child_first=False, returns=None):
        self.name, self.params, self.gen, self.body = name, params, gen, body
        self.child_first, self.returns = child_first, returns


ENUM_LISTS = {
    'compare_func': 'NEVER LESS EQUAL LEQUAL GREATER NOTEQUAL GEQUAL ALWAYS',
    'blend_factor': 'ZERO ONE SRC_COLOR ONE_MINUS_SRC_COLOR DST_COLOR ONE_MINUS_DST_COLOR SRC_ALPHA '
                    'ONE_MINUS_SRC_ALPHA DST_ALPHA ONE_MINUS_DST_ALPHA CONSTANT_COLOR ONE_MINUS_CONSTANT_COLOR '
                    'CONSTANT_ALPHA ONE_MINUS_CONSTANT_ALPHA SRC_ALPHA_SATURATE SRC1_COLOR ONE_MINUS_SRC1_COLOR '
                    'SRC1_ALPHA ONE_MINUS_SRC1_ALPHA',
    'blend_equation': 'FUNC_ADD FUNC_SUBTRACT FUNC_REVERSE_SUBTRACT MIN MAX',
    # KHR_blend_equation_advanced (glBlendEquation only, Mesa llvmpipe has it)
    'blend_equation_advanced': 'MULTIPLY SCREEN OVERLAY DARKEN LIGHTEN COLORDODGE COLORBURN HARDLIGHT SOFTLIGHT '
                               'DIFFERENCE EXCLUSION HSL_HUE HSL_SATURATION HSL_COLOR HSL_LUMINOSITY',
    'stencil_op': 'KEEP ZERO REPLACE INCR DECR INVERT INCR_WRAP DECR_WRAP',
    'face': 'FRONT BACK FRONT_AND_BACK',
    'front_face': 'CW CCW',
    'polygon_mode': 'POINT LINE FILL',
    'shade_model': 'FLAT SMOOTH',
    'logic_op': 'CLEAR AND AND_REVERSE COPY AND_INVERTED NOOP XOR OR NOR EQUIV INVERT OR_REVERSE '
                'COPY_INVERTED OR_INVERTED NAND SET',
    'matrix_mode': 'MODELVIEW PROJECTION TEXTURE ' + ' '.join('MATRIX%d_ARB' % i for i in range(8)),
    'hint_mode': 'DONT_CARE FASTEST NICEST',
    'fog_mode': 'LINEAR EXP EXP2',
    'fog_coord_src': 'FOG_COORD FRAGMENT_DEPTH',
    'color_control': 'SINGLE_COLOR SEPARATE_SPECULAR_COLOR',
    'clip_origin': 'LOWER_LEFT UPPER_LEFT',
    'clip_depth': 'NEGATIVE_ONE_TO_ONE ZERO_TO_ONE',
    'provoking_vertex': 'FIRST_VERTEX_CONVENTION LAST_VERTEX_CONVENTION',
    'clamp_target': 'CLAMP_VERTEX_COLOR CLAMP_FRAGMENT_COLOR CLAMP_READ_COLOR',
    'clamp_mode': 'TRUE FALSE FIXED_ONLY',
    'sprite_origin': 'LOWER_LEFT UPPER_LEFT',
    'point_param': 'POINT_SIZE_MIN POINT_SIZE_MAX POINT_FADE_THRESHOLD_SIZE POINT_SPRITE_COORD_ORIGIN',
    'point_param_vector': 'POINT_SIZE_MIN POINT_SIZE_MAX POINT_FADE_THRESHOLD_SIZE POINT_DISTANCE_ATTENUATION',
}
ENUM_LISTS = {k: ['GL_' + n for n in v.split()] for k, v in ENUM_LISTS.items()}

items = []
commands = []
group_order = []


def item(name, group, fields, emit, units=None, invalidates=None, broadcast=None, manual=False, bitwise=False):
    if group not in group_order:
        group_order.append(group)
    items.append(Item(name, group, fields, emit, units, invalidates, broadcast, manual, bitwise))


def cmd(name, params, gen, body, child_first=False, returns=None):
    commands.append(Cmd(name, params, gen, body, child_first, returns))


# --- Enables (glEnable/glDisable/glIsEnabled) -----------------------------------------
ENABLES_OFF = '''ALPHA_TEST AUTO_NORMAL COLOR_LOGIC_OP COLOR_MATERIAL COLOR_SUM CULL_FACE
  DEPTH_CLAMP DEPTH_TEST FOG FRAMEBUFFER_SRGB LIGHTING LINE_SMOOTH LINE_STIPPLE
  MAP1_COLOR_4 MAP1_INDEX MAP1_NORMAL MAP1_TEXTURE_COORD_1 MAP1_TEXTURE_COORD_2 MAP1_TEXTURE_COORD_3
  MAP1_TEXTURE_COORD_4 MAP1_VERTEX_3 MAP1_VERTEX_4 MAP2_COLOR_4 MAP2_INDEX MAP2_NORMAL
  MAP2_TEXTURE_COORD_1 MAP2_TEXTURE_COORD_2 MAP2_TEXTURE_COORD_3 MAP2_TEXTURE_COORD_4 MAP2_VERTEX_3
  MAP2_VERTEX_4 NORMALIZE POINT_SMOOTH POINT_SPRITE POLYGON_OFFSET_FILL POLYGON_OFFSET_LINE
  POLYGON_OFFSET_POINT POLYGON_SMOOTH POLYGON_STIPPLE PRIMITIVE_RESTART PRIMITIVE_RESTART_FIXED_INDEX
  PROGRAM_POINT_SIZE VERTEX_PROGRAM_TWO_SIDE RASTERIZER_DISCARD RESCALE_NORMAL SAMPLE_ALPHA_TO_COVERAGE
  SAMPLE_ALPHA_TO_ONE SAMPLE_COVERAGE SAMPLE_SHADING SAMPLE_MASK STENCIL_TEST
  TEXTURE_CUBE_MAP_SEAMLESS DEBUG_OUTPUT DEBUG_OUTPUT_SYNCHRONOUS INDEX_LOGIC_OP
  STENCIL_TEST_TWO_SIDE_EXT VERTEX_PROGRAM_ARB FRAGMENT_PROGRAM_ARB FRAGMENT_SHADER_ATI RASTER_POSITION_UNCLIPPED_IBM
  LIGHT0 LIGHT1 LIGHT2 LIGHT3 LIGHT4 LIGHT5 LIGHT6 LIGHT7
  CLIP_DISTANCE0 CLIP_DISTANCE1 CLIP_DISTANCE2 CLIP_DISTANCE3 CLIP_DISTANCE4 CLIP_DISTANCE5
  CLIP_DISTANCE6 CLIP_DISTANCE7'''.split()
ENABLES_ON = 'DITHER MULTISAMPLE BLEND_ADVANCED_COHERENT_KHR'.split()
# The list is what glIsEnabled accepts on a fresh Mesa 22 llvmpipe compatibility context
# (every gl.xml enum tried), less the per-unit, per-index and client-array caps below.
# (GL_PRIMITIVE_RESTART_NV: glIsEnabled takes it, glEnable does not: not covered.)
ENABLE_ALIASES = {}
ENABLE_CAPS = []
ENABLE_ALIAS_CASES = []
for cap, on in [(c, False) for c in ENABLES_OFF] + [(c, True) for c in ENABLES_ON]:
    pname = 'GL_' + cap
    ENABLE_CAPS.append(pname)
    aliases = ENABLE_ALIASES.get(cap, [])
    ENABLE_ALIAS_CASES += [(a, cap.lower()) for a in aliases]
    if cap == 'COLOR_MATERIAL':  # its item comes after the materials (see "Materials" below)
        continue
    item('enable_' + cap.lower(), 'enable', [F(pname, 'bool', default=int(on), aliases=aliases)], 'enable:' + pname)
# Fixed-function texture enables: per texture unit, only for the first
# GL_MAX_TEXTURE_UNITS units (on other units Mesa ignores glEnable/glDisable of
# GL_TEXTURE_1D..., and refuses GL_TEXTURE_GEN_* with GL_INVALID_OPERATION).
TEXTURE_ENABLES = 'TEXTURE_1D TEXTURE_2D TEXTURE_3D TEXTURE_CUBE_MAP TEXTURE_RECTANGLE TEXTURE_GEN_S TEXTURE_GEN_T TEXTURE_GEN_R TEXTURE_GEN_Q'.split()
for cap in TEXTURE_ENABLES:
    beyond = 'invalid_value' if 'GEN' in cap else 'zero'
    item('enable_' + cap.lower(), 'texture_enable', [F('GL_' + cap, 'bool', fixed_function_unit=beyond)],
         'enable:GL_' + cap, units='texture')
ENUM_LISTS['texture_enable_cap'] = ['GL_' + c for c in TEXTURE_ENABLES]
# Client arrays are vertex array object state: glEnable/glDisable of these caps are
# glEnableClientState/glDisableClientState, as Mesa (client_arrays.cpp).
ENUM_LISTS['untracked_cap'] = ['GL_' + c for c in '''VERTEX_ARRAY NORMAL_ARRAY COLOR_ARRAY INDEX_ARRAY
  TEXTURE_COORD_ARRAY EDGE_FLAG_ARRAY FOG_COORD_ARRAY SECONDARY_COLOR_ARRAY'''.split()]
# Per-index caps (glEnablei/glIsEnabledi): blending per draw buffer, the scissor test per
# viewport; glEnable/glDisable set every index, glIsEnabled reads index 0. Their items
# are in the draw_buffer and viewport groups.
INDEXED_ENABLES = [('GL_BLEND', 'blend', 'max_draw_buffers'), ('GL_SCISSOR_TEST', 'scissor_test', 'max_viewports')]
ENUM_LISTS['indexed_cap'] = [c for c, _, _ in INDEXED_ENABLES]
ENUM_LISTS['enable_cap'] = (ENABLE_CAPS + [a for a, _ in ENABLE_ALIAS_CASES] + ENUM_LISTS['texture_enable_cap'] +
                            ENUM_LISTS['untracked_cap'] + ENUM_LISTS['indexed_cap'])

# --- Viewport arrays: viewport, scissor box and test, depth range per viewport -----------
# Defaults are the drawable's size at the first MakeCurrent: Context::set_initial_drawable.
# Mesa keeps viewports as floats (glGetIntegerv rounds them) and depth ranges as floats.
# The non-indexed setters set every viewport; the non-indexed queries read viewport 0.
item('viewport', 'viewport', [F('GL_VIEWPORT', 'float', 4, indexed=True)], 'glViewportIndexedf(%unit, *)',
     units='viewport',
     broadcast='code:const GLfloat* b = v.viewport[unit]; '
               'if (b[0] != GLfloat(GLint(b[0])) || b[1] != GLfloat(GLint(b[1])) || b[2] != GLfloat(GLint(b[2])) || '
               'b[3] != GLfloat(GLint(b[3]))) return false; '
               'd->glViewport(GLint(b[0]), GLint(b[1]), GLsizei(b[2]), GLsizei(b[3]));')
item('scissor_box', 'viewport', [F('GL_SCISSOR_BOX', 'int', 4, indexed=True)], 'glScissorIndexed(%unit, *)',
     units='viewport', broadcast='glScissor(*)')
item('depth_range', 'viewport', [F('GL_DEPTH_RANGE', 'float', 2, [0, 1], norm=True, indexed=True)],
     'glDepthRangeIndexed(%unit, *)', units='viewport', broadcast='glDepthRange(*)')
# Mesa answers glIsEnabledi(GL_SCISSOR_TEST, i) but refuses glGet*i_v(GL_SCISSOR_TEST, i).
item('enable_scissor_test', 'viewport', [F('GL_SCISSOR_TEST', 'bool', indexed='isenabled')],
     'enable:GL_SCISSOR_TEST', units='viewport', broadcast='enable:GL_SCISSOR_TEST')
# As Mesa's set_viewport_no_notify: sizes clamped to GL_MAX_VIEWPORT_DIMS, the origin to
# GL_VIEWPORT_BOUNDS_RANGE.
VIEWPORT_STORE = ('set_viewport(VP, std::clamp<GLfloat>(X, limits_.viewport_bounds[0], limits_.viewport_bounds[1]),\n'
                  '    std::clamp<GLfloat>(Y, limits_.viewport_bounds[0], limits_.viewport_bounds[1]),\n'
                  '    std::min<GLfloat>(W, GLfloat(limits_.max_viewport_dims[0])),\n'
                  '    std::min<GLfloat>(H, GLfloat(limits_.max_viewport_dims[1])));')


def viewport_store(vp, x='x', y='y', w='width', h='height'):
    return VIEWPORT_STORE.replace('VP', vp).replace('X', x).replace('Y', y).replace('W', w).replace('H', h)


cmd('glViewport', 'GLint x, GLint y, GLsizei width, GLsizei height',
    'int:-100:100 int:-100:100 int:-3:5000 int:-3:5000',
    '\n  if (width < 0 || height < 0) return error(GL_INVALID_VALUE);\n'
    '  for (unsigned vp = 0; vp < unsigned(limits_.max_viewports); ++vp)\n    ' +
    viewport_store('vp', 'GLfloat(x)', 'GLfloat(y)', 'GLfloat(width)', 'GLfloat(height)'))
cmd('glViewportIndexedf', 'GLuint index, GLfloat x, GLfloat y, GLfloat width, GLfloat height',
    'uint:0:17 float:-100:100 float:-100:100 float:-3:5000 float:-3:5000',
    '\n  if (index >= unsigned(limits_.max_viewports)) return error(GL_INVALID_VALUE);\n'
    '  if (width < 0 || height < 0) return error(GL_INVALID_VALUE);\n  ' + viewport_store('index'))
cmd('glViewportIndexedfv', 'GLuint index, const GLfloat * v_', 'uint:0:17 fv:4:-3:100',
    '\n  if (index >= unsigned(limits_.max_viewports)) return error(GL_INVALID_VALUE);\n'
    '  if (v_[2] < 0 || v_[3] < 0) return error(GL_INVALID_VALUE);\n  ' +
    viewport_store('index', 'v_[0]', 'v_[1]', 'v_[2]', 'v_[3]'))
# Mesa checks the range, then every size, before it sets any viewport. Like Mesa 22 the
# array forms compute first + count in unsigned arithmetic and have no check of count
# < 0 (a negative count that does not wrap past the limit sets nothing, no error).
cmd('glViewportArrayv', 'GLuint first, GLsizei count, const GLfloat * v_', 'uint:0:17 int:-1:4 fv:16:-1:100',
    '\n  if (first + GLuint(count) > unsigned(limits_.max_viewports)) return error(GL_INVALID_VALUE);\n'
    '  for (GLsizei i = 0; i < count; ++i)\n'
    '    if (v_[4 * i + 2] < 0 || v_[4 * i + 3] < 0) return error(GL_INVALID_VALUE);\n'
    '  for (GLsizei i = 0; i < count; ++i) {\n    const GLfloat* p = v_ + 4 * i;\n    ' +
    viewport_store('first + GLuint(i)', 'p[0]', 'p[1]', 'p[2]', 'p[3]') + '\n  }')
cmd('glScissor', 'GLint x, GLint y, GLsizei width, GLsizei height',
    'int:-100:100 int:-100:100 int:-3:5000 int:-3:5000', '''
  if (width < 0 || height < 0) return error(GL_INVALID_VALUE);
  for (unsigned vp = 0; vp < unsigned(limits_.max_viewports); ++vp) set_scissor_box(vp, x, y, width, height);''')
cmd('glScissorIndexed', 'GLuint index, GLint left, GLint bottom, GLsizei width, GLsizei height',
    'uint:0:17 int:-100:100 int:-100:100 int:-3:5000 int:-3:5000', '''
  if (index >= unsigned(limits_.max_viewports)) return error(GL_INVALID_VALUE);
  if (width < 0 || height < 0) return error(GL_INVALID_VALUE);
  set_scissor_box(index, left, bottom, width, height);''')
cmd('glScissorIndexedv', 'GLuint index, const GLint * v_', 'uint:0:17 iv:4:-3:100', '''
  if (index >= unsigned(limits_.max_viewports)) return error(GL_INVALID_VALUE);
  if (v_[2] < 0 || v_[3] < 0) return error(GL_INVALID_VALUE);
  set_scissor_box(index, v_[0], v_[1], v_[2], v_[3]);''')
cmd('glScissorArrayv', 'GLuint first, GLsizei count, const GLint * v_', 'uint:0:17 int:-1:4 iv:16:-1:100', '''
  if (first + GLuint(count) > unsigned(limits_.max_viewports)) return error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < count; ++i)
    if (v_[4 * i + 2] < 0 || v_[4 * i + 3] < 0) return error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < count; ++i)
    set_scissor_box(first + GLuint(i), v_[4 * i], v_[4 * i + 1], v_[4 * i + 2], v_[4 * i + 3]);''')
cmd('glDepthRange', 'GLdouble n, GLdouble f', 'double:-0.5:1.5 double:-0.5:1.5', '''
  for (unsigned vp = 0; vp < unsigned(limits_.max_viewports); ++vp) set_depth_range(vp, clamp01(n), clamp01(f));''')
cmd('glDepthRangef', 'GLfloat n, GLfloat f', 'float:-0.5:1.5 float:-0.5:1.5', '''
  for (unsigned vp = 0; vp < unsigned(limits_.max_viewports); ++vp) set_depth_range(vp, clamp01(n), clamp01(f));''')
cmd('glDepthRangeIndexed', 'GLuint index, GLdouble n, GLdouble f', 'uint:0:17 double:-0.5:1.5 double:-0.5:1.5', '''
  if (index >= unsigned(limits_.max_viewports)) return error(GL_INVALID_VALUE);
  set_depth_range(index, clamp01(n), clamp01(f));''')
cmd('glDepthRangeArrayv', 'GLuint first, GLsizei count, const GLdouble * v_', 'uint:0:17 int:-1:4 dv:8:-0.5:1.5', '''
  if (first + GLuint(count) > unsigned(limits_.max_viewports)) return error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < count; ++i) set_depth_range(first + GLuint(i), clamp01(v_[2 * i]), clamp01(v_[2 * i + 1]));''')

# --- Clear values ---------------------------------------------------------------------
item('color_clear_value', 'clear', [F('GL_COLOR_CLEAR_VALUE', 'float', 4, norm=True, clamp=True)], 'glClearColor(*)')
item('depth_clear_value', 'clear', [F('GL_DEPTH_CLEAR_VALUE', 'double', 1, 1, norm=True)], 'glClearDepth(*)')
item('stencil_clear_value', 'clear', [F('GL_STENCIL_CLEAR_VALUE', 'int')], 'glClearStencil(*)')
item('accum_clear_value', 'clear', [F('GL_ACCUM_CLEAR_VALUE', 'float', 4, norm=True)], 'glClearAccum(*)')
item('index_clear_value', 'clear', [F('GL_INDEX_CLEAR_VALUE', 'uint')], 'glClearIndex(*)')  # Mesa keeps a GLuint
cmd('glClearColor', 'GLfloat r, GLfloat g, GLfloat b, GLfloat a',
    'float:-2:2 float:-2:2 float:-2:2 float:-2:2', 'set_color_clear_value(r, g, b, a); attrib_group_set(GL_COLOR_BUFFER_BIT);')
# attrib_group_set: Mesa 22.3 setters that mark their group changed for glPopAttrib
# (ctx->PopAttribState) even when the value stays (tested: StateAttribStacks.*).
cmd('glClearDepth', 'GLdouble d', 'double:-1:2', 'set_depth_clear_value(clamp01(d)); attrib_group_set(GL_DEPTH_BUFFER_BIT);')
cmd('glClearDepthf', 'GLfloat d', 'float:-1:2', 'set_depth_clear_value(clamp01(d)); attrib_group_set(GL_DEPTH_BUFFER_BIT);')
cmd('glClearStencil', 'GLint s', 'int:-5:300', 'set_stencil_clear_value(s); attrib_group_set(GL_STENCIL_BUFFER_BIT);')
cmd('glClearAccum', 'GLfloat r, GLfloat g, GLfloat b, GLfloat a',
    'float:-2:2 float:-2:2 float:-2:2 float:-2:2',
    'set_accum_clear_value(clampm11(r), clampm11(g), clampm11(b), clampm11(a));')
cmd('glClearIndex', 'GLfloat c', 'float:0:300', 'set_index_clear_value(to_enum(c)); attrib_group_set(GL_COLOR_BUFFER_BIT);')

# Stencil masks start as Mesa has them for an 8-bit stencil buffer (all ones, 0xFF);
# values set later are returned as given.
# --- Write masks ----------------------------------------------------------------------
item('depth_writemask', 'masks', [F('GL_DEPTH_WRITEMASK', 'bool', 1, 1)], 'glDepthMask(*)')
item('stencil_writemask', 'masks', [F('GL_STENCIL_WRITEMASK', 'uint', 1, 0xFF)],
     'glStencilMaskSeparate(GL_FRONT, *)')
item('stencil_back_writemask', 'masks', [F('GL_STENCIL_BACK_WRITEMASK', 'uint', 1, 0xFF)],
     'glStencilMaskSeparate(GL_BACK, *)')
# Mesa keeps a GLuint and returns it as GL_INT: all ones is -1.
item('index_writemask', 'masks', [F('GL_INDEX_WRITEMASK', 'int', 1, -1)], 'glIndexMask(*)')
cmd('glDepthMask', 'GLboolean flag', 'bool', 'set_depth_writemask(flag);')
cmd('glIndexMask', 'GLuint mask', 'uint:0:4294967295', 'set_index_writemask(GLint(mask));')
cmd('glStencilMask', 'GLuint mask', 'uint:0:4294967295',
    'set_stencil_writemask(mask); set_stencil_back_writemask(mask);')
cmd('glStencilMaskSeparate', 'GLenum face, GLuint mask', 'enum:face uint:0:4294967295', '''
  if (!is_face(face)) return error(GL_INVALID_ENUM);
  attrib_group_set(GL_STENCIL_BUFFER_BIT);
  if (face != GL_BACK) set_stencil_writemask(mask);
  if (face != GL_FRONT) set_stencil_back_writemask(mask);''')

# --- Blending: per draw buffer (enable, factors, equations, color mask); one color -------
# The non-indexed setters set every draw buffer, the non-indexed queries read buffer 0.
item('enable_blend', 'draw_buffer', [F('GL_BLEND', 'bool', indexed=True)], 'enable:GL_BLEND', units='draw_buffer',
     broadcast='enable:GL_BLEND')
item('blend_func', 'draw_buffer', [F('GL_BLEND_SRC_RGB', 'enum', 1, 'GL_ONE', aliases=['GL_BLEND_SRC'], indexed=True),
                                   F('GL_BLEND_DST_RGB', 'enum', 1, 'GL_ZERO', aliases=['GL_BLEND_DST'], indexed=True),
                                   F('GL_BLEND_SRC_ALPHA', 'enum', 1, 'GL_ONE', indexed=True),
                                   F('GL_BLEND_DST_ALPHA', 'enum', 1, 'GL_ZERO', indexed=True)],
     'glBlendFuncSeparatei(%unit, *)', units='draw_buffer', broadcast='glBlendFuncSeparate(*)')
# Advanced equations exist only for glBlendEquation(i) (both parts equal).
item('blend_equation', 'draw_buffer', [F('GL_BLEND_EQUATION_RGB', 'enum', 1, 'GL_FUNC_ADD', indexed=True),
                                       F('GL_BLEND_EQUATION_ALPHA', 'enum', 1, 'GL_FUNC_ADD', indexed=True)],
     'code:(void)cursor; if (v.blend_equation_rgb[unit][0] == v.blend_equation_alpha[unit][0]) '
     'd->glBlendEquationi(unit, v.blend_equation_rgb[unit][0]); '
     'else d->glBlendEquationSeparatei(unit, v.blend_equation_rgb[unit][0], v.blend_equation_alpha[unit][0]);',
     units='draw_buffer',
     broadcast='code:if (v.blend_equation_rgb[unit][0] == v.blend_equation_alpha[unit][0]) '
               'd->glBlendEquation(v.blend_equation_rgb[unit][0]); '
               'else d->glBlendEquationSeparate(v.blend_equation_rgb[unit][0], v.blend_equation_alpha[unit][0]);')
item('color_writemask', 'draw_buffer', [F('GL_COLOR_WRITEMASK', 'bool', 4, 1, indexed=True)],
     'glColorMaski(%unit, *)', units='draw_buffer', broadcast='glColorMask(*)')
item('blend_color', 'blend', [F('GL_BLEND_COLOR', 'float', 4, norm=True, clamp=True)], 'glBlendColor(*)')
ALL_BUFFERS = 'for (unsigned buf = 0; buf < unsigned(limits_.max_draw_buffers); ++buf) '
BUFFER_INDEX_CHECK = '\n  if (buf >= GLuint(limits_.max_draw_buffers)) return error(GL_INVALID_VALUE);'
cmd('glBlendFunc', 'GLenum sfactor, GLenum dfactor', 'enum:blend_factor enum:blend_factor', '''
  if (!is_blend_factor(sfactor) || !is_blend_factor(dfactor)) return error(GL_INVALID_ENUM);
  note_blend_func(-1, sfactor, dfactor, sfactor, dfactor);
  ''' + ALL_BUFFERS + 'set_blend_func(buf, sfactor, dfactor, sfactor, dfactor);')
cmd('glBlendFuncSeparate', 'GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha, GLenum dfactorAlpha',
    'enum:blend_factor enum:blend_factor enum:blend_factor enum:blend_factor', '''
  if (!is_blend_factor(sfactorRGB) || !is_blend_factor(dfactorRGB) || !is_blend_factor(sfactorAlpha) ||
      !is_blend_factor(dfactorAlpha))
    return error(GL_INVALID_ENUM);
  note_blend_func(-1, sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha);
  ''' + ALL_BUFFERS + 'set_blend_func(buf, sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha);')
cmd('glBlendFunci', 'GLuint buf, GLenum src, GLenum dst', 'uint:0:9 enum:blend_factor enum:blend_factor',
    BUFFER_INDEX_CHECK + '''
  if (!is_blend_factor(src) || !is_blend_factor(dst)) return error(GL_INVALID_ENUM);
  note_blend_func(int(buf), src, dst, src, dst);
  set_blend_func(buf, src, dst, src, dst);''')
cmd('glBlendFuncSeparatei', 'GLuint buf, GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha, GLenum dstAlpha',
    'uint:0:9 enum:blend_factor enum:blend_factor enum:blend_factor enum:blend_factor', BUFFER_INDEX_CHECK + '''
  if (!is_blend_factor(srcRGB) || !is_blend_factor(dstRGB) || !is_blend_factor(srcAlpha) ||
      !is_blend_factor(dstAlpha))
    return error(GL_INVALID_ENUM);
  note_blend_func(int(buf), srcRGB, dstRGB, srcAlpha, dstAlpha);
  set_blend_func(buf, srcRGB, dstRGB, srcAlpha, dstAlpha);''')
cmd('glBlendEquation', 'GLenum mode', 'enum:blend_equation|enum:blend_equation_advanced', '''
  if (!is_blend_equation(mode) && !is_blend_equation_advanced(mode)) return error(GL_INVALID_ENUM);
  note_blend_equation(-1, mode, mode);
  ''' + ALL_BUFFERS + 'set_blend_equation(buf, mode, mode);')
cmd('glBlendEquationSeparate', 'GLenum modeRGB, GLenum modeAlpha', 'enum:blend_equation enum:blend_equation', '''
  if (!is_blend_equation(modeRGB) || !is_blend_equation(modeAlpha)) return error(GL_INVALID_ENUM);
  note_blend_equation(-1, modeRGB, modeAlpha);
  ''' + ALL_BUFFERS + 'set_blend_equation(buf, modeRGB, modeAlpha);')
cmd('glBlendEquationi', 'GLuint buf, GLenum mode', 'uint:0:9 enum:blend_equation|enum:blend_equation_advanced',
    BUFFER_INDEX_CHECK + '''
  if (!is_blend_equation(mode) && !is_blend_equation_advanced(mode)) return error(GL_INVALID_ENUM);
  note_blend_equation(int(buf), mode, mode);
  set_blend_equation(buf, mode, mode);''')
cmd('glBlendEquationSeparatei', 'GLuint buf, GLenum modeRGB, GLenum modeAlpha',
    'uint:0:9 enum:blend_equation enum:blend_equation', BUFFER_INDEX_CHECK + '''
  if (!is_blend_equation(modeRGB) || !is_blend_equation(modeAlpha)) return error(GL_INVALID_ENUM);
  note_blend_equation(int(buf), modeRGB, modeAlpha);
  set_blend_equation(buf, modeRGB, modeAlpha);''')
# Unlike glDepthMask, normalized by Mesa.
cmd('glColorMask', 'GLboolean r, GLboolean g, GLboolean b, GLboolean a', 'bool bool bool bool',
    ALL_BUFFERS + 'set_color_writemask(buf, r != 0, g != 0, b != 0, a != 0);')
cmd('glColorMaski', 'GLuint buf, GLboolean r, GLboolean g, GLboolean b, GLboolean a', 'uint:0:9 bool bool bool bool',
    BUFFER_INDEX_CHECK + '\n  set_color_writemask(buf, r != 0, g != 0, b != 0, a != 0);')
# Attribute stacks (attrib_stacks.cpp, as Mesa 22.3's attrib.c); in the random tests
# through tests/state/attrib_stack_oracle.cpp (masks the tracker restores exactly).
cmd('glPushAttrib', 'GLbitfield mask', 'none', 'push_attrib(mask);')
cmd('glPopAttrib', '', 'none', 'pop_attrib();')
cmd('glPushClientAttrib', 'GLbitfield mask', 'none', 'push_client_attrib(mask);')
cmd('glPopClientAttrib', '', 'none', 'pop_client_attrib();')
cmd('glBlendColor', 'GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha',
    'float:-2:2 float:-2:2 float:-2:2 float:-2:2', 'set_blend_color(red, green, blue, alpha);')

# --- Depth and stencil tests ----------------------------------------------------------
item('depth_func', 'depth', [F('GL_DEPTH_FUNC', 'enum', 1, 'GL_LESS')], 'glDepthFunc(*)')
cmd('glDepthFunc', 'GLenum func', 'enum:compare_func', '''
  if (!is_compare_func(func)) return error(GL_INVALID_ENUM);
  set_depth_func(func);''')
for face, prefix in (('FRONT', 'GL_STENCIL_'), ('BACK', 'GL_STENCIL_BACK_')):
    low = face.lower()
    item('stencil_func_' + low, 'stencil', [F(prefix + 'FUNC', 'enum', 1, 'GL_ALWAYS'),
                                            F(prefix + 'REF', 'int', 1, 0),
                                            F(prefix + 'VALUE_MASK', 'uint', 1, 0xFF)],
         'glStencilFuncSeparate(GL_%s, *)' % face)
    item('stencil_op_' + low, 'stencil', [F(prefix + 'FAIL', 'enum', 1, 'GL_KEEP'),
                                          F(prefix + 'PASS_DEPTH_FAIL', 'enum', 1, 'GL_KEEP'),
                                          F(prefix + 'PASS_DEPTH_PASS', 'enum', 1, 'GL_KEEP')],
         'glStencilOpSeparate(GL_%s, *)' % face)
cmd('glStencilFunc', 'GLenum func, GLint ref, GLuint mask', 'enum:compare_func int:-5:300 uint:0:4294967295', '''
  if (!is_compare_func(func)) return error(GL_INVALID_ENUM);
  set_stencil_func_front(func, ref, mask);
  set_stencil_func_back(func, ref, mask);''')
cmd('glStencilFuncSeparate', 'GLenum face, GLenum func, GLint ref, GLuint mask',
    'enum:face enum:compare_func int:-5:300 uint:0:4294967295', '''
  if (!is_face(face) || !is_compare_func(func)) return error(GL_INVALID_ENUM);
  attrib_group_set(GL_STENCIL_BUFFER_BIT);
  if (face != GL_BACK) set_stencil_func_front(func, ref, mask);
  if (face != GL_FRONT) set_stencil_func_back(func, ref, mask);''')
cmd('glStencilOp', 'GLenum fail, GLenum zfail, GLenum zpass', 'enum:stencil_op enum:stencil_op enum:stencil_op', '''
  if (!is_stencil_op(fail) || !is_stencil_op(zfail) || !is_stencil_op(zpass)) return error(GL_INVALID_ENUM);
  set_stencil_op_front(fail, zfail, zpass);
  set_stencil_op_back(fail, zfail, zpass);''')
cmd('glStencilOpSeparate', 'GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass',
    'enum:face enum:stencil_op enum:stencil_op enum:stencil_op', '''
  if (!is_face(face) || !is_stencil_op(sfail) || !is_stencil_op(dpfail) || !is_stencil_op(dppass))
    return error(GL_INVALID_ENUM);
  if (face != GL_BACK) set_stencil_op_front(sfail, dpfail, dppass);
  if (face != GL_FRONT) set_stencil_op_back(sfail, dpfail, dppass);''')

# --- Rasterization --------------------------------------------------------------------
item('cull_face_mode', 'raster', [F('GL_CULL_FACE_MODE', 'enum', 1, 'GL_BACK')], 'glCullFace(*)')
item('front_face', 'raster', [F('GL_FRONT_FACE', 'enum', 1, 'GL_CCW')], 'glFrontFace(*)')
item('polygon_mode_front', 'raster', [F('GL_POLYGON_MODE', 'enum', 2, ['GL_FILL', 'GL_FILL'])],
     'glPolygonMode(GL_FRONT, v.polygon_mode[0]); d->glPolygonMode(GL_BACK, v.polygon_mode[1])')
# GL 4.6's clamp shares the item: glPolygonOffset sets it to 0. Emitted with glPolygonOffset
# while it is 0, so destinations without ARB_polygon_offset_clamp never see the new command.
item('polygon_offset', 'raster', [F('GL_POLYGON_OFFSET_FACTOR', 'float'), F('GL_POLYGON_OFFSET_UNITS', 'float'),
                                  F('GL_POLYGON_OFFSET_CLAMP', 'float')],
     'code:if (v.polygon_offset_clamp[0] == 0) d->glPolygonOffset(v.polygon_offset_factor[0], v.polygon_offset_units[0]); '
     'else d->glPolygonOffsetClamp(v.polygon_offset_factor[0], v.polygon_offset_units[0], v.polygon_offset_clamp[0]);')
item('line_width', 'raster', [F('GL_LINE_WIDTH', 'float', 1, 1)], 'glLineWidth(*)')
item('point_size', 'raster', [F('GL_POINT_SIZE', 'float', 1, 1)], 'glPointSize(*)')
item('shade_model', 'raster', [F('GL_SHADE_MODEL', 'enum', 1, 'GL_SMOOTH')], 'glShadeModel(*)')
item('line_stipple', 'raster', [F('GL_LINE_STIPPLE_REPEAT', 'int', 1, 1), F('GL_LINE_STIPPLE_PATTERN', 'int', 1, 0xFFFF)],
     'glLineStipple(*)')
item('provoking_vertex', 'raster', [F('GL_PROVOKING_VERTEX', 'enum', 1, 'GL_LAST_VERTEX_CONVENTION')],
     'glProvokingVertex(*)')
item('point_size_min', 'raster', [F('GL_POINT_SIZE_MIN', 'float', 1, 0)], 'glPointParameterf(GL_POINT_SIZE_MIN, *)')
# The default is the largest point size (llvmpipe: 255; Context uses Limits::max_point_size).
item('point_size_max', 'raster', [F('GL_POINT_SIZE_MAX', 'float', 1, 255)], 'glPointParameterf(GL_POINT_SIZE_MAX, *)')
item('point_distance_attenuation', 'raster', [F('GL_POINT_DISTANCE_ATTENUATION', 'float', 3, [1, 0, 0])],
     'glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, &point_distance_attenuation)')
item('point_fade_threshold_size', 'raster', [F('GL_POINT_FADE_THRESHOLD_SIZE', 'float', 1, 1)],
     'glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, *)')
item('point_sprite_coord_origin', 'raster', [F('GL_POINT_SPRITE_COORD_ORIGIN', 'enum', 1, 'GL_UPPER_LEFT')],
     'glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, *)')
cmd('glCullFace', 'GLenum mode', 'enum:face', '''
  if (!is_face(mode)) return error(GL_INVALID_ENUM);
  set_cull_face_mode(mode);''')
cmd('glFrontFace', 'GLenum mode', 'enum:front_face', '''
  if (!is_front_face(mode)) return error(GL_INVALID_ENUM);
  set_front_face(mode);''')
cmd('glPolygonMode', 'GLenum face, GLenum mode', 'enum:face enum:polygon_mode', '''
  if (!is_face(face) || !is_polygon_mode(mode)) return error(GL_INVALID_ENUM);
  set_polygon_mode_front(face == GL_BACK ? v.polygon_mode[0] : mode, face == GL_FRONT ? v.polygon_mode[1] : mode);''')
cmd('glPolygonOffset', 'GLfloat factor, GLfloat units', 'float:-4:4 float:-4:4', 'set_polygon_offset(factor, units, 0.0f);')
cmd('glPolygonOffsetClamp', 'GLfloat factor, GLfloat units, GLfloat clamp', 'float:-4:4 float:-4:4 float:-4:4',
    'set_polygon_offset(factor, units, clamp);')
cmd('glLineWidth', 'GLfloat width', 'float:-1:8', '''
  if (!(width > 0)) return error(GL_INVALID_VALUE);
  set_line_width(width);''')
cmd('glPointSize', 'GLfloat size', 'float:-1:8', '''
  if (!(size > 0)) return error(GL_INVALID_VALUE);
  set_point_size(size);''')
cmd('glShadeModel', 'GLenum mode', 'enum:shade_model', '''
  if (!is_shade_model(mode)) return error(GL_INVALID_ENUM);
  set_shade_model(mode);''')
cmd('glLineStipple', 'GLint factor, GLushort pattern', 'int:-3:300 uint:0:65535',
    'set_line_stipple(std::clamp<GLint>(factor, 1, 256), pattern);')
cmd('glProvokingVertex', 'GLenum mode', 'enum:provoking_vertex', '''
  if (!is_provoking_vertex(mode)) return error(GL_INVALID_ENUM);
  set_provoking_vertex(mode);''')
# Shared by glPointParameter{f,i}{,v}: `p` holds the values as floats; the scalar forms
# give (param, 0, 0), as Mesa does, also for the vector pname.
POINT_PARAM_BODY = '''
  const GLfloat param = p[0];
  switch (pname) {
    case GL_POINT_DISTANCE_ATTENUATION: set_point_distance_attenuation(p[0], p[1], p[2]); return;
    case GL_POINT_SIZE_MIN: if (param < 0) return error(GL_INVALID_VALUE); set_point_size_min(param); return;
    case GL_POINT_SIZE_MAX: if (param < 0) return error(GL_INVALID_VALUE); set_point_size_max(param); return;
    case GL_POINT_FADE_THRESHOLD_SIZE: if (param < 0) return error(GL_INVALID_VALUE); set_point_fade_threshold_size(param); return;
    case GL_POINT_SPRITE_COORD_ORIGIN:
      if (!is_sprite_origin(to_enum(param))) return error(GL_INVALID_VALUE);
      set_point_sprite_coord_origin(to_enum(param)); return;
    default: return error(GL_INVALID_ENUM);
  }'''
cmd('glPointParameterf', 'GLenum pname, GLfloat param_',
    'enum:point_param float:-1:4|enum:sprite_origin', 'const GLfloat p[3] = {param_, 0, 0};' + POINT_PARAM_BODY)
cmd('glPointParameteri', 'GLenum pname, GLint param_',
    'enum:point_param int:-1:4|enum:sprite_origin', 'const GLfloat p[3] = {GLfloat(param_), 0, 0};' + POINT_PARAM_BODY)
cmd('glPointParameterfv', 'GLenum pname, const GLfloat * params', 'enum:point_param_vector fv:4:-1:4', '''
  GLfloat p[3] = {params[0], 0, 0};
  if (pname == GL_POINT_DISTANCE_ATTENUATION) p[1] = params[1], p[2] = params[2];''' + POINT_PARAM_BODY)
# (In a display list Mesa records {params[0], 0, 0}: display_lists.py RECORDED_AS.)
cmd('glPointParameteriv', 'GLenum pname, const GLint * params', 'enum:point_param_vector iv:4:-1:4', '''
  GLfloat p[3] = {GLfloat(params[0]), 0, 0};
  if (pname == GL_POINT_DISTANCE_ATTENUATION) p[1] = GLfloat(params[1]), p[2] = GLfloat(params[2]);''' + POINT_PARAM_BODY)

# --- Multisample ----------------------------------------------------------------------
item('sample_coverage', 'multisample', [F('GL_SAMPLE_COVERAGE_VALUE', 'float', 1, 1),
                                        F('GL_SAMPLE_COVERAGE_INVERT', 'bool', 1, 0)], 'glSampleCoverage(*)')
item('min_sample_shading', 'multisample', [F('GL_MIN_SAMPLE_SHADING_VALUE', 'float', 1, 0)],
     'glMinSampleShading(*)')
cmd('glSampleCoverage', 'GLfloat value, GLboolean invert', 'float:-1:2 bool',
    'set_sample_coverage(clamp01(value), invert);  // Mesa keeps the GLboolean as given')
cmd('glMinSampleShading', 'GLfloat value', 'float:-1:2', 'set_min_sample_shading(clamp01(value));')
# Per mask word; Mesa answers it indexed only (glGetIntegerv: GL_INVALID_ENUM) and as a
# signed int (all ones: -1).
item('sample_mask_value', 'sample_mask', [F('GL_SAMPLE_MASK_VALUE', 'uint', 1, 0xFFFFFFFF, plain=False, indexed=True)],
     'glSampleMaski(%unit, *)', units='sample_mask')
cmd('glSampleMaski', 'GLuint maskNumber, GLbitfield mask', 'uint:0:2 uint:0:4294967295', '''
  if (maskNumber >= GLuint(limits_.max_sample_mask_words)) return error(GL_INVALID_VALUE);
  set_sample_mask_value(maskNumber, mask);''')

# --- Fragment: alpha test, logic op, color clamping ------------------------------------
item('alpha_func', 'fragment', [F('GL_ALPHA_TEST_FUNC', 'enum', 1, 'GL_ALWAYS'),
                                F('GL_ALPHA_TEST_REF', 'float', 1, 0, norm=True, clamp=True)], 'glAlphaFunc(*)')
item('logic_op_mode', 'fragment', [F('GL_LOGIC_OP_MODE', 'enum', 1, 'GL_COPY')], 'glLogicOp(*)')
item('clamp_vertex_color', 'fragment', [F('GL_CLAMP_VERTEX_COLOR', 'enum', 1, 'GL_TRUE')],
     'glClampColor(GL_CLAMP_VERTEX_COLOR, *)')
item('clamp_fragment_color', 'fragment', [F('GL_CLAMP_FRAGMENT_COLOR', 'enum', 1, 'GL_FIXED_ONLY')],
     'glClampColor(GL_CLAMP_FRAGMENT_COLOR, *)')
item('clamp_read_color', 'fragment', [F('GL_CLAMP_READ_COLOR', 'enum', 1, 'GL_FIXED_ONLY')],
     'glClampColor(GL_CLAMP_READ_COLOR, *)')
cmd('glAlphaFunc', 'GLenum func, GLfloat ref', 'enum:compare_func float:-1:2', '''
  if (!is_compare_func(func)) return error(GL_INVALID_ENUM);
  set_alpha_func(func, ref);''')
cmd('glLogicOp', 'GLenum opcode', 'enum:logic_op', '''
  if (!is_logic_op(opcode)) return error(GL_INVALID_ENUM);
  set_logic_op_mode(opcode);''')
cmd('glClampColor', 'GLenum target, GLenum clamp', 'enum:clamp_target enum:clamp_mode', '''
  if (!is_clamp_target(target) || !is_clamp_mode(clamp)) return error(GL_INVALID_ENUM);
  // (the fragment color marks GL_COLOR_BUFFER_BIT | GL_ENABLE_BIT only when it changes)
  if (target == GL_CLAMP_VERTEX_COLOR) attrib_group_set(GL_LIGHTING_BIT | GL_ENABLE_BIT);
  else if (target == GL_CLAMP_READ_COLOR) attrib_group_set(GL_COLOR_BUFFER_BIT | GL_ENABLE_BIT);
  if (target == GL_CLAMP_VERTEX_COLOR) set_clamp_vertex_color(clamp);
  else if (target == GL_CLAMP_FRAGMENT_COLOR) set_clamp_fragment_color(clamp);
  else set_clamp_read_color(clamp);''')

# --- Hints ----------------------------------------------------------------------------
HINTS = '''PERSPECTIVE_CORRECTION_HINT POINT_SMOOTH_HINT LINE_SMOOTH_HINT POLYGON_SMOOTH_HINT FOG_HINT
  GENERATE_MIPMAP_HINT TEXTURE_COMPRESSION_HINT FRAGMENT_SHADER_DERIVATIVE_HINT'''.split()
ENUM_LISTS['hint_target'] = ['GL_' + h for h in HINTS]
for h in HINTS:
    item(h.lower(), 'hint', [F('GL_' + h, 'enum', 1, 'GL_DONT_CARE')], 'glHint(GL_%s, *)' % h)
cmd('glHint', 'GLenum target, GLenum mode', 'enum:hint_target enum:hint_mode', '''
  if (!is_hint_mode(mode)) return error(GL_INVALID_ENUM);
  switch (target) {
%s
    default: return error(GL_INVALID_ENUM);
  }''' % '\n'.join('    case GL_%s: set_%s(mode); return;' % (h, h.lower()) for h in HINTS))

# --- Pixel store (pack and unpack) ----------------------------------------------------
PIXEL_BOOL = 'SWAP_BYTES LSB_FIRST'.split()
PIXEL_INT = '''ROW_LENGTH IMAGE_HEIGHT SKIP_ROWS SKIP_PIXELS SKIP_IMAGES COMPRESSED_BLOCK_WIDTH
  COMPRESSED_BLOCK_HEIGHT COMPRESSED_BLOCK_DEPTH COMPRESSED_BLOCK_SIZE'''.split()
pixel_cases = []
ENUM_LISTS['pixel_store'] = []
for direction in ('PACK', 'UNPACK'):
    group = 'pixel_' + direction.lower()
    for n in PIXEL_BOOL + PIXEL_INT + ['ALIGNMENT']:
        pname = 'GL_%s_%s' % (direction, n)
        ENUM_LISTS['pixel_store'].append(pname)
        fid = pname[3:].lower()
        t = 'bool' if n in PIXEL_BOOL else 'int'
        item(fid, group, [F(pname, t, 1, 4 if n == 'ALIGNMENT' else 0)], 'glPixelStorei(%s, *)' % pname)
        if n in PIXEL_BOOL:
            pixel_cases.append('    case %s: set_%s(param != 0); return;' % (pname, fid))
        elif n == 'ALIGNMENT':
            pixel_cases.append('    case %s: if (param != 1 && param != 2 && param != 4 && param != 8) '
                               'return error(GL_INVALID_VALUE); set_%s(param); return;' % (pname, fid))
        else:
            pixel_cases.append('    case %s: if (param < 0) return error(GL_INVALID_VALUE); set_%s(param); return;'
                               % (pname, fid))
item('pack_invert_mesa', 'pixel_pack_mesa', [F('GL_PACK_INVERT_MESA', 'bool')], 'glPixelStorei(GL_PACK_INVERT_MESA, *)')
ENUM_LISTS['pixel_store'].append('GL_PACK_INVERT_MESA')
pixel_cases.append('    case GL_PACK_INVERT_MESA: set_pack_invert_mesa(GLboolean(param)); return;')  # kept as given
PIXEL_BODY = '''
  switch (pname) {
%s
    default: return error(GL_INVALID_ENUM);
  }''' % '\n'.join(pixel_cases)
cmd('glPixelStorei', 'GLenum pname, GLint param', 'enum:pixel_store int:-2:9', PIXEL_BODY)
cmd('glPixelStoref', 'GLenum pname, GLfloat param_f', 'enum:pixel_store float:-2:9',
    'const GLint param = iround(param_f);' + PIXEL_BODY)

# --- Pixel transfer and zoom (compatibility) -------------------------------------------
PIXEL_TRANSFER_FLOAT = ('RED_SCALE RED_BIAS GREEN_SCALE GREEN_BIAS BLUE_SCALE BLUE_BIAS ALPHA_SCALE ALPHA_BIAS '
                        'DEPTH_SCALE DEPTH_BIAS').split()
PIXEL_TRANSFER_INT = 'INDEX_SHIFT INDEX_OFFSET'.split()
PIXEL_TRANSFER_BOOL = 'MAP_COLOR MAP_STENCIL'.split()
transfer_cases = []
for n in PIXEL_TRANSFER_FLOAT + PIXEL_TRANSFER_INT + PIXEL_TRANSFER_BOOL:
    t = 'float' if n in PIXEL_TRANSFER_FLOAT else 'int' if n in PIXEL_TRANSFER_INT else 'bool'
    default = 1 if n.endswith('_SCALE') else 0
    item(n.lower(), 'pixel_transfer', [F('GL_' + n, t, 1, default)],
         'glPixelTransferf(GL_%s, *)' % n if t == 'float' else 'glPixelTransferi(GL_%s, *)' % n)
    value = {'float': 'param', 'int': 'to_int(param)', 'bool': 'param != 0.0f'}[t]
    transfer_cases.append('    case GL_%s: set_%s(%s); return;' % (n, n.lower(), value))
ENUM_LISTS['pixel_transfer'] = ['GL_' + n for n in PIXEL_TRANSFER_FLOAT + PIXEL_TRANSFER_INT + PIXEL_TRANSFER_BOOL]
PIXEL_TRANSFER_BODY = '''
  switch (pname) {
%s
    default: return error(GL_INVALID_ENUM);
  }''' % '\n'.join(transfer_cases)
# Mesa's glPixelTransferi is glPixelTransferf((GLfloat) param).
cmd('glPixelTransferf', 'GLenum pname, GLfloat param', 'enum:pixel_transfer float:-3:3', PIXEL_TRANSFER_BODY)
cmd('glPixelTransferi', 'GLenum pname, GLint param_i', 'enum:pixel_transfer int:-3:3',
    'const GLfloat param = GLfloat(param_i);' + PIXEL_TRANSFER_BODY)
item('pixel_zoom', 'pixel_transfer', [F('GL_ZOOM_X', 'float', 1, 1), F('GL_ZOOM_Y', 'float', 1, 1)], 'glPixelZoom(*)')
cmd('glPixelZoom', 'GLfloat xfactor, GLfloat yfactor', 'float:-3:3 float:-3:3', 'set_pixel_zoom(xfactor, yfactor);')
# Pixel maps (hand-written, pixel_maps.cpp: Context::pixel_maps_, answered by glGetPixelMap*
# and GL_PIXEL_MAP_*_SIZE, left to the stream by Diff/Switch). Random calls: legacy_oracle.cpp
# (sizes around the powers of two and the table limit, an unpack buffer now and then).
cmd('glPixelMapfv', 'GLenum map, GLsizei mapsize, const GLfloat * values', 'none',
    'pixel_map(map, mapsize, PixelMapForm::f, values);')
cmd('glPixelMapuiv', 'GLenum map, GLsizei mapsize, const GLuint * values', 'none',
    'pixel_map(map, mapsize, PixelMapForm::ui, values);')
cmd('glPixelMapusv', 'GLenum map, GLsizei mapsize, const GLushort * values', 'none',
    'pixel_map(map, mapsize, PixelMapForm::us, values);')

# Evaluator maps (hand-written, evaluator_maps.cpp: Context::evaluator_maps_, answered by
# glGetMap*v, glGetnMap*v left to GL, left to the stream by Diff/Switch). Random calls:
# evaluator_map_oracle.cpp (every target, orders and strides around the limits).
cmd('glMap1f', 'GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat * points', 'none',
    'map1(target, u1, u2, stride, order, points, nullptr);')
cmd('glMap1d', 'GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble * points', 'none',
    'map1(target, GLfloat(u1), GLfloat(u2), stride, order, nullptr, points);')
cmd('glMap2f', 'GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2, '
    'GLint vstride, GLint vorder, const GLfloat * points', 'none',
    'map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points, nullptr);')
cmd('glMap2d', 'GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1, GLdouble v2, '
    'GLint vstride, GLint vorder, const GLdouble * points', 'none',
    'map2(target, GLfloat(u1), GLfloat(u2), ustride, uorder, GLfloat(v1), GLfloat(v2), vstride, vorder, nullptr, '
    'points);')

# --- Evaluator grids (compatibility) ---------------------------------------------------
item('map1_grid', 'evaluator', [F('GL_MAP1_GRID_DOMAIN', 'float', 2, [0, 1]), F('GL_MAP1_GRID_SEGMENTS', 'int', 1, 1)],
     'glMapGrid1f(v.map1_grid_segments[0], v.map1_grid_domain[0], v.map1_grid_domain[1])')
item('map2_grid', 'evaluator', [F('GL_MAP2_GRID_DOMAIN', 'float', 4, [0, 1, 0, 1]),
                                F('GL_MAP2_GRID_SEGMENTS', 'int', 2, [1, 1])],
     'glMapGrid2f(v.map2_grid_segments[0], v.map2_grid_domain[0], v.map2_grid_domain[1], '
     'v.map2_grid_segments[1], v.map2_grid_domain[2], v.map2_grid_domain[3])')
cmd('glMapGrid1f', 'GLint un, GLfloat u1, GLfloat u2', 'int:-1:20 float:-2:2 float:-2:2', '''
  if (un < 1) return error(GL_INVALID_VALUE);
  attrib_group_set(GL_EVAL_BIT);
  set_map1_grid(u1, u2, un);''')
cmd('glMapGrid2f', 'GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2',
    'int:-1:20 float:-2:2 float:-2:2 int:-1:20 float:-2:2 float:-2:2', '''
  if (un < 1 || vn < 1) return error(GL_INVALID_VALUE);
  attrib_group_set(GL_EVAL_BIT);
  set_map2_grid(u1, u2, v1, v2, un, vn);''')
# Mesa's double forms convert and call the float ones.
cmd('glMapGrid1d', 'GLint un, GLdouble u1, GLdouble u2', 'int:-1:20 double:-2:2 double:-2:2', 'glMapGrid1f(un, GLfloat(u1), GLfloat(u2));')
cmd('glMapGrid2d', 'GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2',
    'int:-1:20 double:-2:2 double:-2:2 int:-1:20 double:-2:2 double:-2:2',
    'glMapGrid2f(un, GLfloat(u1), GLfloat(u2), vn, GLfloat(v1), GLfloat(v2));')

# --- Fog ------------------------------------------------------------------------------
item('fog_mode', 'fog', [F('GL_FOG_MODE', 'enum', 1, 'GL_EXP')], 'glFogi(GL_FOG_MODE, *)')
item('fog_density', 'fog', [F('GL_FOG_DENSITY', 'float', 1, 1)], 'glFogf(GL_FOG_DENSITY, *)')
item('fog_start', 'fog', [F('GL_FOG_START', 'float', 1, 0)], 'glFogf(GL_FOG_START, *)')
item('fog_end', 'fog', [F('GL_FOG_END', 'float', 1, 1)], 'glFogf(GL_FOG_END, *)')
item('fog_index', 'fog', [F('GL_FOG_INDEX', 'float', 1, 0)], 'glFogf(GL_FOG_INDEX, *)')
# Mesa ignores a fog color equal to its current one clamped (see FOG_BODY below), so
# the emitter first sets a color in [0,1] that differs from the wanted one, then that.
item('fog_color', 'fog', [F('GL_FOG_COLOR', 'float', 4, norm=True, clamp=True)],
     'code:{ const GLfloat other[4] = {v.fog_color[0] == 0.5f ? 0.25f : 0.5f, 0.5f, 0.5f, 0.5f}; '
     'd->glFogfv(GL_FOG_COLOR, other); d->glFogfv(GL_FOG_COLOR, v.fog_color); }')
item('fog_coord_src', 'fog', [F('GL_FOG_COORD_SRC', 'enum', 1, 'GL_FRAGMENT_DEPTH')], 'glFogi(GL_FOG_COORD_SRC, *)')
ENUM_LISTS['fog_vector'] = ['GL_FOG_MODE', 'GL_FOG_DENSITY', 'GL_FOG_START', 'GL_FOG_END', 'GL_FOG_INDEX',
                            'GL_FOG_COORD_SRC', 'GL_FOG_COLOR']
# The scalar forms take GL_FOG_COLOR too in Mesa (as {param, 0, 0, 0}).
ENUM_LISTS['fog_scalar'] = ENUM_LISTS['fog_vector']
# Shared by glFog{f,i}{,v}: `p` holds the values as floats (colors from integers already
# mapped to [-1,1]), as Mesa's _mesa_Fogfv receives them.
FOG_BODY = '''
  switch (pname) {
    case GL_FOG_MODE: {
      const GLenum m = to_enum(p[0]);
      if (!is_fog_mode(m)) return error(GL_INVALID_ENUM);
      set_fog_mode(m); return;
    }
    case GL_FOG_DENSITY: if (p[0] < 0) return error(GL_INVALID_VALUE); set_fog_density(p[0]); return;
    case GL_FOG_START: set_fog_start(p[0]); return;
    case GL_FOG_END: set_fog_end(p[0]); return;
    case GL_FOG_INDEX: set_fog_index(p[0]); return;
    case GL_FOG_COLOR:
      // As Mesa 22: a color equal to the current color clamped to [0,1] changes nothing
      // (not even the unclamped color glGet returns while clamping is off).
      if (p[0] == clamp01(v.fog_color[0]) && p[1] == clamp01(v.fog_color[1]) && p[2] == clamp01(v.fog_color[2]) &&
          p[3] == clamp01(v.fog_color[3]))
        return;
      set_fog_color(p[0], p[1], p[2], p[3]);
      return;
    case GL_FOG_COORD_SRC: {
      const GLenum m = to_enum(p[0]);
      if (!is_fog_coord_src(m)) return error(GL_INVALID_ENUM);
      set_fog_coord_src(m); return;
    }
    default: return error(GL_INVALID_ENUM);
  }'''
cmd('glFogf', 'GLenum pname, GLfloat param', 'enum:fog_scalar float:-1:3|enum:fog_mode|enum:fog_coord_src',
    'const GLfloat p[4] = {param, 0, 0, 0};' + FOG_BODY)
# Mesa's glFogi passes {float(param), 0, 0, 0} on to glFogfv, also for GL_FOG_COLOR.
cmd('glFogi', 'GLenum pname, GLint param', 'enum:fog_scalar int:-1:3|enum:fog_mode|enum:fog_coord_src',
    'const GLfloat p[4] = {GLfloat(param), 0, 0, 0};' + FOG_BODY)
cmd('glFogfv', 'GLenum pname, const GLfloat * params', 'enum:fog_vector fv:4:-1.5:1.5', '''
  GLfloat p[4] = {params[0], 0, 0, 0};
  if (pname == GL_FOG_COLOR) for (int i = 1; i < 4; ++i) p[i] = params[i];''' + FOG_BODY)
cmd('glFogiv', 'GLenum pname, const GLint * params', 'enum:fog_vector iv:4:-3:3', '''
  GLfloat p[4] = {GLfloat(params[0]), 0, 0, 0};
  if (pname == GL_FOG_COLOR) for (int i = 0; i < 4; ++i) p[i] = int_to_float_norm(params[i]);''' + FOG_BODY)

# --- Lighting model -------------------------------------------------------------------
item('light_model_ambient', 'lighting', [F('GL_LIGHT_MODEL_AMBIENT', 'float', 4, [0.2, 0.2, 0.2, 1], norm=True)],
     'glLightModelfv(GL_LIGHT_MODEL_AMBIENT, &light_model_ambient)')
item('light_model_local_viewer', 'lighting', [F('GL_LIGHT_MODEL_LOCAL_VIEWER', 'bool')],
     'glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, *)')
item('light_model_two_side', 'lighting', [F('GL_LIGHT_MODEL_TWO_SIDE', 'bool')], 'glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, *)')
item('light_model_color_control', 'lighting', [F('GL_LIGHT_MODEL_COLOR_CONTROL', 'enum', 1, 'GL_SINGLE_COLOR')],
     'glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, *)')
# The scalar forms take GL_LIGHT_MODEL_AMBIENT too in Mesa (as {param, 0, 0, 0}).
ENUM_LISTS['light_model_vector'] = ['GL_LIGHT_MODEL_LOCAL_VIEWER', 'GL_LIGHT_MODEL_TWO_SIDE',
                                    'GL_LIGHT_MODEL_COLOR_CONTROL', 'GL_LIGHT_MODEL_AMBIENT']
ENUM_LISTS['light_model_scalar'] = ENUM_LISTS['light_model_vector']
LIGHT_MODEL_BODY = '''
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: set_light_model_ambient(p[0], p[1], p[2], p[3]); return;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: set_light_model_local_viewer(p[0] != 0); return;
    case GL_LIGHT_MODEL_TWO_SIDE: set_light_model_two_side(p[0] != 0); return;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      const GLenum m = to_enum(p[0]);
      if (!is_color_control(m)) return error(GL_INVALID_ENUM);
      set_light_model_color_control(m); return;
    }
    default: return error(GL_INVALID_ENUM);
  }'''
cmd('glLightModelf', 'GLenum pname, GLfloat param', 'enum:light_model_scalar bool|enum:color_control',
    'const GLfloat p[4] = {param, 0, 0, 0};' + LIGHT_MODEL_BODY)
cmd('glLightModeli', 'GLenum pname, GLint param', 'enum:light_model_scalar bool|enum:color_control', '''
  GLfloat p[4] = {GLfloat(param), 0, 0, 0};
  if (pname == GL_LIGHT_MODEL_AMBIENT) for (int i = 0; i < 4; ++i) p[i] = int_to_float_norm(i ? 0 : param);''' +
    LIGHT_MODEL_BODY)
cmd('glLightModelfv', 'GLenum pname, const GLfloat * params', 'enum:light_model_vector fv:4:-1.5:1.5', '''
  GLfloat p[4] = {params[0], 0, 0, 0};
  if (pname == GL_LIGHT_MODEL_AMBIENT) for (int i = 1; i < 4; ++i) p[i] = params[i];''' + LIGHT_MODEL_BODY)
# Mesa's glLightModeliv reads four values for the ambient color, one for the scalars and
# none for another pname.
cmd('glLightModeliv', 'GLenum pname, const GLint * params', 'enum:light_model_vector iv:4:-3:3', '''
  GLfloat p[4] = {0, 0, 0, 0};
  if (pname == GL_LIGHT_MODEL_AMBIENT) for (int i = 0; i < 4; ++i) p[i] = int_to_float_norm(params[i]);
  else if (pname == GL_LIGHT_MODEL_LOCAL_VIEWER || pname == GL_LIGHT_MODEL_TWO_SIDE ||
           pname == GL_LIGHT_MODEL_COLOR_CONTROL) p[0] = GLfloat(params[0]);''' + LIGHT_MODEL_BODY)

# --- Color material ---------------------------------------------------------------------
# glColorMaterial while GL_COLOR_MATERIAL is on copies the current color into the
# material: emitted with it off in the destination (see "Materials" below).
item('color_material', 'lighting', [F('GL_COLOR_MATERIAL_FACE', 'enum', 1, 'GL_FRONT_AND_BACK'),
                                    F('GL_COLOR_MATERIAL_PARAMETER', 'enum', 1, 'GL_AMBIENT_AND_DIFFUSE')],
     'code:d->glDisable(GL_COLOR_MATERIAL); d->glColorMaterial(v.color_material_face[0], '
     'v.color_material_parameter[0]);', invalidates='enable_color_material')
ENUM_LISTS['color_material_mode'] = ['GL_EMISSION', 'GL_AMBIENT', 'GL_DIFFUSE', 'GL_SPECULAR', 'GL_AMBIENT_AND_DIFFUSE']
cmd('glColorMaterial', 'GLenum face, GLenum mode', 'enum:face enum:color_material_mode', '''
  if (!is_face(face) || !is_color_material_mode(mode)) return error(GL_INVALID_ENUM);
  set_color_material(face, mode);
  color_material_follow();''')

# --- Lights (GL_LIGHT0..7): answered by glGetLightfv/glGetLightiv ---------------------
# Positions and spot directions are stored in eye coordinates: transformed by the
# modelview when set (direction by its upper 3x3, as Mesa does). Their emitters set them
# under an identity modelview, then put back the destination's (`from`'s) top.
# Light 0's diffuse and specular start at 1 (Context's constructor).
LIGHT_FIELDS = [  # (item, pname, count, default, normalized in glGetLightiv, approximate)
    ('ambient', 'GL_AMBIENT', 4, [0, 0, 0, 1], True, False),
    ('diffuse', 'GL_DIFFUSE', 4, [0, 0, 0, 1], True, False),
    ('specular', 'GL_SPECULAR', 4, [0, 0, 0, 1], True, False),
    ('position', 'GL_POSITION', 4, [0, 0, 1, 0], False, True),
    ('spot_direction', 'GL_SPOT_DIRECTION', 3, [0, 0, -1], False, True),
    ('spot_exponent', 'GL_SPOT_EXPONENT', 1, 0, False, False),
    ('spot_cutoff', 'GL_SPOT_CUTOFF', 1, 180, False, False),
    ('constant_attenuation', 'GL_CONSTANT_ATTENUATION', 1, 1, False, False),
    ('linear_attenuation', 'GL_LINEAR_ATTENUATION', 1, 0, False, False),
    ('quadratic_attenuation', 'GL_QUADRATIC_ATTENUATION', 1, 0, False, False),
]
for name, pname, count, default, norm, approx in LIGHT_FIELDS:
    fid = 'light_' + name
    call = 'd->glLightfv(GL_LIGHT0 + unit, %s, v.%s[unit]);' % (pname, fid)
    if approx:
        emit = ('code:(void)cursor; d->glMatrixMode(GL_MODELVIEW); d->glLoadIdentity(); ' + call +
                ' d->glLoadMatrixf(from ? from->modelview_top : Context::kIdentityMatrix);')
    else:
        emit = 'code:(void)cursor; ' + call
    item(fid, 'light', [F(pname, 'float', count, default, norm=norm, approx=approx, id=fid, plain=False,
                          query='light')],
         emit, units='light', invalidates='matrix_mode' if approx else None)
ENUM_LISTS['light'] = ['GL_LIGHT%d' % i for i in range(8)]
ENUM_LISTS['light_parameter'] = [p for _, p, _, _, _, _ in LIGHT_FIELDS]
LIGHT_BODY = '''
  const GLuint l = light - GL_LIGHT0;
  if (light < GL_LIGHT0 || l >= GLuint(limits_.max_lights)) return error(GL_INVALID_ENUM);
  const GLfloat* m = v.modelview_top;
  switch (pname) {
    case GL_AMBIENT: set_light_ambient(l, p[0], p[1], p[2], p[3]); return;
    case GL_DIFFUSE: set_light_diffuse(l, p[0], p[1], p[2], p[3]); return;
    case GL_SPECULAR: set_light_specular(l, p[0], p[1], p[2], p[3]); return;
    case GL_POSITION:
      set_light_position(l, m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12] * p[3],
                         m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13] * p[3],
                         m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14] * p[3],
                         m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15] * p[3]);
      return;
    case GL_SPOT_DIRECTION:
      set_light_spot_direction(l, m[0] * p[0] + m[4] * p[1] + m[8] * p[2], m[1] * p[0] + m[5] * p[1] + m[9] * p[2],
                               m[2] * p[0] + m[6] * p[1] + m[10] * p[2]);
      return;
    case GL_SPOT_EXPONENT:
      if (p[0] < 0 || p[0] > 128) return error(GL_INVALID_VALUE);
      set_light_spot_exponent(l, p[0]);
      return;
    case GL_SPOT_CUTOFF:
      if ((p[0] < 0 || p[0] > 90) && p[0] != 180) return error(GL_INVALID_VALUE);
      set_light_spot_cutoff(l, p[0]);
      return;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      if (p[0] < 0) return error(GL_INVALID_VALUE);
      if (pname == GL_CONSTANT_ATTENUATION) set_light_constant_attenuation(l, p[0]);
      else if (pname == GL_LINEAR_ATTENUATION) set_light_linear_attenuation(l, p[0]);
      else set_light_quadratic_attenuation(l, p[0]);
      return;
    default: return error(GL_INVALID_ENUM);
  }'''
LIGHT_ARGS = 'float:-2:2|float:0:130|float:0:95|float:180:180'
# Mesa's scalar forms pass {param, 0, 0, 0} to the vector form, for the vector pnames too;
# glLightiv maps colors from the integer range (INT_TO_FLOAT) and converts the rest.
cmd('glLightf', 'GLenum light, GLenum pname, GLfloat param', 'enum:light enum:light_parameter ' + LIGHT_ARGS,
    'const GLfloat p[4] = {param, 0, 0, 0};' + LIGHT_BODY)
cmd('glLighti', 'GLenum light, GLenum pname, GLint param', 'enum:light enum:light_parameter int:-2:200', '''
  GLfloat p[4] = {GLfloat(param), 0, 0, 0};
  if (pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR)
    for (int i = 0; i < 4; ++i) p[i] = int_to_float_norm(i ? 0 : param);''' + LIGHT_BODY)
# The vector forms read only as many values as the pname has (a scalar pname's array may
# hold one: ASan caught the 4-value read in a display list's record).
LIGHT_COUNT = '''
  const int count = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR || pname == GL_POSITION ? 4
                    : pname == GL_SPOT_DIRECTION ? 3 : 1;'''
cmd('glLightfv', 'GLenum light, GLenum pname, const GLfloat * params', 'enum:light enum:light_parameter fv:4:-2:2', LIGHT_COUNT + '''
  GLfloat p[4] = {0, 0, 0, 0};
  for (int i = 0; i < count; ++i) p[i] = params[i];''' + LIGHT_BODY)
cmd('glLightiv', 'GLenum light, GLenum pname, const GLint * params', 'enum:light enum:light_parameter iv:4:-3:100', LIGHT_COUNT + '''
  GLfloat p[4] = {0, 0, 0, 0};
  const bool color = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
  for (int i = 0; i < count; ++i) p[i] = color ? int_to_float_norm(params[i]) : GLfloat(params[i]);''' + LIGHT_BODY)

# --- User clip planes (glClipPlane, answered by glGetClipPlane) --------------------------
# Stored in eye coordinates: transformed by the inverse of the modelview when set
# (Context::clip_plane, planes.cpp; Mesa takes the identity for a singular modelview).
# The emitter sets them under an identity modelview (whose inverse is exact), then puts
# back the destination's top, as the lights do. Their enables are GL_CLIP_DISTANCEi
# (the same enums as GL_CLIP_PLANEi).
item('clip_plane', 'clip_plane', [F('GL_CLIP_PLANE0', 'float', 4, id='clip_plane', plain=False, query='clip_plane',
                                    approx=True)],
     'code:(void)cursor; d->glMatrixMode(GL_MODELVIEW); d->glLoadIdentity(); '
     'const GLdouble eq[4] = {v.clip_plane[unit][0], v.clip_plane[unit][1], v.clip_plane[unit][2], '
     'v.clip_plane[unit][3]}; d->glClipPlane(GL_CLIP_PLANE0 + unit, eq); '
     'd->glLoadMatrixf(from ? from->modelview_top : Context::kIdentityMatrix);',
     units='clip_plane', invalidates='matrix_mode')
ENUM_LISTS['clip_plane'] = ['GL_CLIP_PLANE%d' % i for i in range(6)] + ['(GL_CLIP_PLANE0 + 6)', '(GL_CLIP_PLANE0 + 7)']  # gl.xml stops at 5
# inverse_guard: the random tests keep the modelview well conditioned for this call (two
# correct float inverses of an ill-conditioned matrix differ beyond any tolerance).
cmd('glClipPlane', 'GLenum plane, const GLdouble * equation', 'inverse_guard enum:clip_plane dv:4:-2:2',
    'clip_plane(plane, equation);')

# --- Texture coordinate generation (glTexGen*, answered by glGetTexGen{f,i,d}v) ----------
# Per coordinate unit and coordinate: the mode, the object plane as given, the eye plane
# transformed by the inverse of the modelview when set (Context::tex_gen, planes.cpp;
# emitted under an identity modelview, as the clip planes). Past the coordinate units
# Mesa refuses glTexGen and glGetTexGen (GL_INVALID_OPERATION). The fields answer
# glGetTexGen by coordinate and pname (Context::tex_gen_field), not by pname alone.
TEX_GEN_COORDS = ['S', 'T', 'R', 'Q']
for k, c in enumerate(TEX_GEN_COORDS):
    low = c.lower()
    plane = [1 if i == k else 0 for i in range(4)] if k < 2 else [0, 0, 0, 0]
    item('tex_gen_mode_' + low, 'tex_gen', [F('GL_TEXTURE_GEN_MODE', 'enum', 1, 'GL_EYE_LINEAR', id='tex_gen_mode_' + low,
                                               plain=False, query='tex_gen')],
         'glTexGeni(GL_%s, GL_TEXTURE_GEN_MODE, GLint(*))' % c, units='texture_coord')
    item('object_plane_' + low, 'tex_gen', [F('GL_OBJECT_PLANE', 'float', 4, plane, id='object_plane_' + low,
                                              plain=False, query='tex_gen')],
         'glTexGenfv(GL_%s, GL_OBJECT_PLANE, &object_plane_%s)' % (c, low), units='texture_coord')
    item('eye_plane_' + low, 'tex_gen', [F('GL_EYE_PLANE', 'float', 4, plane, id='eye_plane_' + low, plain=False,
                                           query='tex_gen', approx=True)],
         'code:cursor.select(d, unit); d->glMatrixMode(GL_MODELVIEW); d->glLoadIdentity(); '
         'd->glTexGenfv(GL_%s, GL_EYE_PLANE, v.eye_plane_%s[unit]); '
         'd->glLoadMatrixf(from ? from->modelview_top : Context::kIdentityMatrix);' % (c, low),
         units='texture_coord', invalidates='matrix_mode')
ENUM_LISTS['tex_gen_coord'] = ['GL_' + c for c in TEX_GEN_COORDS]
ENUM_LISTS['tex_gen_pname'] = ['GL_TEXTURE_GEN_MODE', 'GL_OBJECT_PLANE', 'GL_EYE_PLANE']
ENUM_LISTS['tex_gen_mode'] = ['GL_OBJECT_LINEAR', 'GL_EYE_LINEAR', 'GL_SPHERE_MAP', 'GL_NORMAL_MAP', 'GL_REFLECTION_MAP']
# Mesa's scalar forms pass {param, 0, 0, 0} on, for the plane pnames too.
cmd('glTexGeni', 'GLenum coord, GLenum pname, GLint param', 'inverse_guard enum:tex_gen_coord enum:tex_gen_pname enum:tex_gen_mode|int:-1:2', '''
  const GLfloat p[4] = {GLfloat(param), 0, 0, 0};
  tex_gen(coord, pname, p);''')
cmd('glTexGenf', 'GLenum coord, GLenum pname, GLfloat param', 'inverse_guard enum:tex_gen_coord enum:tex_gen_pname enum:tex_gen_mode|float:-2:2', '''
  const GLfloat p[4] = {param, 0, 0, 0};
  tex_gen(coord, pname, p);''')
cmd('glTexGend', 'GLenum coord, GLenum pname, GLdouble param',
    'inverse_guard enum:tex_gen_coord enum:tex_gen_pname enum:tex_gen_mode|double:-2:2', '''
  const GLfloat p[4] = {GLfloat(param), 0, 0, 0};
  tex_gen(coord, pname, p);''')
# The vector forms read 4 values for the planes only (as Mesa's glTexGeniv; another pname's
# array may hold one: StateValuesByPname).
cmd('glTexGenfv', 'GLenum coord, GLenum pname, const GLfloat * params', 'inverse_guard enum:tex_gen_coord enum:tex_gen_pname fv:4:-2:2', '''
  GLfloat p[4] = {params[0], 0, 0, 0};
  if (pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE) for (int i = 1; i < 4; ++i) p[i] = params[i];
  tex_gen(coord, pname, p);''')
cmd('glTexGeniv', 'GLenum coord, GLenum pname, const GLint * params', 'inverse_guard enum:tex_gen_coord enum:tex_gen_pname iv:4:-3:3', '''
  GLfloat p[4] = {GLfloat(params[0]), 0, 0, 0};
  if (pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE) for (int i = 1; i < 4; ++i) p[i] = GLfloat(params[i]);
  tex_gen(coord, pname, p);''')
cmd('glTexGendv', 'GLenum coord, GLenum pname, const GLdouble * params', 'inverse_guard enum:tex_gen_coord enum:tex_gen_pname dv:4:-2:2', '''
  GLfloat p[4] = {GLfloat(params[0]), 0, 0, 0};
  if (pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE) for (int i = 1; i < 4; ++i) p[i] = GLfloat(params[i]);
  tex_gen(coord, pname, p);''')

# --- Matrix stacks: modelview, projection, texture (per coordinate set), program -------
# Each stack is one item: the top (what glGet answers), the depth, and the levels below
# the top (storage only; levels at or above the depth are kept zero so that equal stacks
# compare equal). The operations are hand-written (matrix_stacks.cpp, float math in
# Mesa's order) and mark the item. Depths are Mesa's; GL_CURRENT_MATRIX_ARB, its depth
# and the transposed matrices are derived queries (Context::derived_query).
# The emitter restores the lower levels only when they or the depth differ from the
# destination's (`from`), popping to depth 1 and pushing each level; then loads the top.
# It changes the destination's matrix mode, which the matrix_mode item then restores.
IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
MATRIX_STACKS = [  # (name, unit kind, GL mode expression, depth, top pname, depth pname)
    ('modelview', None, 'GL_MODELVIEW', 32, 'GL_MODELVIEW_MATRIX', 'GL_MODELVIEW_STACK_DEPTH'),
    ('projection', None, 'GL_PROJECTION', 32, 'GL_PROJECTION_MATRIX', 'GL_PROJECTION_STACK_DEPTH'),
    ('texture', 'texture_coord', 'GL_TEXTURE', 10, 'GL_TEXTURE_MATRIX', 'GL_TEXTURE_STACK_DEPTH'),
    ('program', 'program_matrix', 'GL_MATRIX0_ARB + unit', 4, None, None),
]
for name, units, mode, depth, top_pname, depth_pname in MATRIX_STACKS:
    u = '[unit]' if units else ''
    top, dep, saved = 'v.%s_top%s' % (name, u), 'v.%s_depth%s[0]' % (name, u), 'v.%s_saved%s' % (name, u)
    ftop, fdep, fsaved = 'from->%s_top%s' % (name, u), 'from->%s_depth%s[0]' % (name, u), 'from->%s_saved%s' % (name, u)
    select = 'cursor.select(d, unit); ' if units == 'texture_coord' else '(void)cursor; '
    # The texture stacks answer only for units below GL_MAX_TEXTURE_COORDS.
    beyond = 'invalid_operation' if units == 'texture_coord' else False
    emit = ('code:' + select + 'd->glMatrixMode(%s); ' % mode +
            'const GLint have = from ? %s : 1; ' % fdep +
            'if (!from || have != %s || std::memcmp(%s, %s, sizeof %s) != 0) { ' % (dep, fsaved, saved, saved) +
            'for (GLint k = have; k > 1; --k) d->glPopMatrix(); ' +
            'for (GLint k = 0; k + 1 < %s; ++k) { d->glLoadMatrixf(%s + 16 * k); d->glPushMatrix(); } } ' % (dep, saved) +
            'd->glLoadMatrixf(%s);' % top)
    item(name + '_matrix_stack', 'matrix_' + name,
         [F(top_pname, 'float', 16, IDENTITY, norm=True, approx=True, id=name + '_top', fixed_function_unit=beyond),
          F(depth_pname, 'int', 1, 1, id=name + '_depth', fixed_function_unit=beyond),
          F(None, 'float', 16 * (depth - 1), 0, id=name + '_saved')],
         emit, units=units, invalidates='matrix_mode', manual=True)
MATRIX_DEPTHS = dict((name, depth) for name, _, _, depth, _, _ in MATRIX_STACKS)

# Matrix operations apply to the stack glMatrixMode selected (texture: the active unit's).
# The random tests keep the active unit below GL_MAX_TEXTURE_COORDS while the mode is
# GL_TEXTURE ('matrix_guard'): Mesa 22 has 32 texture stacks and indexes past them for
# units 32 and up (unit 191 crashes it); the tracker refuses, as the spec says.
cmd('glLoadIdentity', '', 'matrix_guard', 'matrix_load(kIdentityMatrix);')
cmd('glLoadMatrixf', 'const GLfloat * m', 'matrix_guard fv:16:-2:2', 'matrix_load(m);')
cmd('glLoadMatrixd', 'const GLdouble * m', 'matrix_guard dv:16:-2:2', 'matrix_load(to_float_matrix(m).data());')
cmd('glMultMatrixf', 'const GLfloat * m', 'matrix_guard fv:16:-2:2', 'matrix_multiply(m);')
cmd('glMultMatrixd', 'const GLdouble * m', 'matrix_guard dv:16:-2:2', 'matrix_multiply(to_float_matrix(m).data());')
cmd('glLoadTransposeMatrixf', 'const GLfloat * m', 'matrix_guard fv:16:-2:2', 'matrix_load(transposed(m).data());')
cmd('glMultTransposeMatrixf', 'const GLfloat * m', 'matrix_guard fv:16:-2:2', 'matrix_multiply(transposed(m).data());')
cmd('glLoadTransposeMatrixd', 'const GLdouble * m', 'matrix_guard dv:16:-2:2',
    'matrix_load(transposed(to_float_matrix(m).data()).data());')
cmd('glMultTransposeMatrixd', 'const GLdouble * m', 'matrix_guard dv:16:-2:2',
    'matrix_multiply(transposed(to_float_matrix(m).data()).data());')
cmd('glTranslatef', 'GLfloat x, GLfloat y, GLfloat z', 'matrix_guard float:-3:3 float:-3:3 float:-3:3',
    'matrix_translate(x, y, z);')
cmd('glTranslated', 'GLdouble x, GLdouble y, GLdouble z', 'matrix_guard double:-3:3 double:-3:3 double:-3:3',
    'matrix_translate(GLfloat(x), GLfloat(y), GLfloat(z));')
cmd('glScalef', 'GLfloat x, GLfloat y, GLfloat z', 'matrix_guard float:-2:2 float:-2:2 float:-2:2',
    'matrix_scale(x, y, z);')
cmd('glScaled', 'GLdouble x, GLdouble y, GLdouble z', 'matrix_guard double:-2:2 double:-2:2 double:-2:2',
    'matrix_scale(GLfloat(x), GLfloat(y), GLfloat(z));')
cmd('glRotatef', 'GLfloat angle, GLfloat x, GLfloat y, GLfloat z',
    'matrix_guard float:-360:360 float:-1:1 float:-1:1 float:-1:1', 'matrix_rotate(angle, x, y, z);')
cmd('glRotated', 'GLdouble angle, GLdouble x, GLdouble y, GLdouble z',
    'matrix_guard double:-360:360 double:-1:1 double:-1:1 double:-1:1',
    'matrix_rotate(GLfloat(angle), GLfloat(x), GLfloat(y), GLfloat(z));')
cmd('glFrustum', 'GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble zNear, GLdouble zFar',
    'matrix_guard double:-2:0 double:0:2 double:-2:0 double:0:2 double:-0.5:2 double:0:20', '''
  if (zNear <= 0 || zFar <= 0 || zNear == zFar || left == right || top == bottom) return error(GL_INVALID_VALUE);
  matrix_frustum(GLfloat(left), GLfloat(right), GLfloat(bottom), GLfloat(top), GLfloat(zNear), GLfloat(zFar));''')
cmd('glOrtho', 'GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble zNear, GLdouble zFar',
    'matrix_guard double:-2:0 double:0:2 double:-2:0 double:0:2 double:-2:2 double:-2:2', '''
  if (left == right || bottom == top || zNear == zFar) return error(GL_INVALID_VALUE);
  matrix_ortho(GLfloat(left), GLfloat(right), GLfloat(bottom), GLfloat(top), GLfloat(zNear), GLfloat(zFar));''')
cmd('glPushMatrix', '', 'matrix_guard', 'matrix_push();')
cmd('glPopMatrix', '', 'matrix_guard', 'matrix_pop();')

# --- Transform ------------------------------------------------------------------------
item('matrix_mode', 'transform', [F('GL_MATRIX_MODE', 'enum', 1, 'GL_MODELVIEW')], 'glMatrixMode(*)')
item('clip_control', 'transform', [F('GL_CLIP_ORIGIN', 'enum', 1, 'GL_LOWER_LEFT'),
                                   F('GL_CLIP_DEPTH_MODE', 'enum', 1, 'GL_NEGATIVE_ONE_TO_ONE')], 'glClipControl(*)')
# Mesa 22 accepts GL_TEXTUREi (i < GL_MAX_TEXTURE_COORDS) without error, leaving
# GL_MATRIX_MODE as it was.
cmd('glMatrixMode', 'GLenum mode', 'enum:matrix_mode', '''
  if (mode >= GL_TEXTURE0 && mode < GL_TEXTURE0 + GLenum(limits_.max_texture_units)) return;
  if (!is_matrix_mode(mode)) return error(GL_INVALID_ENUM);
  if (mode == GL_TEXTURE) attrib_group_set(GL_TRANSFORM_BIT);  // Mesa's early return spares only it
  set_matrix_mode(mode);''')
cmd('glClipControl', 'GLenum origin, GLenum depth', 'enum:clip_origin enum:clip_depth', '''
  if (!is_clip_origin(origin) || !is_clip_depth(depth)) return error(GL_INVALID_ENUM);
  set_clip_control(origin, depth);''')

# --- Vertex processing: primitive restart, patches ------------------------------------
item('primitive_restart_index', 'vertex', [F('GL_PRIMITIVE_RESTART_INDEX', 'int', 1, 0)], 'glPrimitiveRestartIndex(*)')
item('patch_vertices', 'vertex', [F('GL_PATCH_VERTICES', 'int', 1, 3)], 'glPatchParameteri(GL_PATCH_VERTICES, *)')
item('patch_default_outer_level', 'vertex', [F('GL_PATCH_DEFAULT_OUTER_LEVEL', 'float', 4, 1)],
     'glPatchParameterfv(GL_PATCH_DEFAULT_OUTER_LEVEL, &patch_default_outer_level)')
item('patch_default_inner_level', 'vertex', [F('GL_PATCH_DEFAULT_INNER_LEVEL', 'float', 2, 1)],
     'glPatchParameterfv(GL_PATCH_DEFAULT_INNER_LEVEL, &patch_default_inner_level)')
cmd('glPrimitiveRestartIndex', 'GLuint index', 'uint:0:4294967295', 'set_primitive_restart_index(GLint(index));  // Mesa returns it as a signed int')
cmd('glPatchParameteri', 'GLenum pname, GLint value', 'enum:patch_int int:-1:40', '''
  if (pname != GL_PATCH_VERTICES) return error(GL_INVALID_ENUM);
  if (value <= 0 || value > limits_.max_patch_vertices) return error(GL_INVALID_VALUE);
  set_patch_vertices(value);''')
ENUM_LISTS['patch_int'] = ['GL_PATCH_VERTICES']
ENUM_LISTS['patch_float'] = ['GL_PATCH_DEFAULT_OUTER_LEVEL', 'GL_PATCH_DEFAULT_INNER_LEVEL']
cmd('glPatchParameterfv', 'GLenum pname, const GLfloat * values', 'enum:patch_float fv:4:-2:8', '''
  if (pname == GL_PATCH_DEFAULT_OUTER_LEVEL) set_patch_default_outer_level(values[0], values[1], values[2], values[3]);
  else if (pname == GL_PATCH_DEFAULT_INNER_LEVEL) set_patch_default_inner_level(values[0], values[1]);
  else error(GL_INVALID_ENUM);''')

# --- Current vertex attributes --------------------------------------------------------
# A color set while GL_COLOR_MATERIAL is on goes into the material too: emitted with it
# off in the destination (see "Materials" below); the setters call color_material_follow().
item('current_color', 'current', [F('GL_CURRENT_COLOR', 'float', 4, 1, norm=True)],
     'code:d->glDisable(GL_COLOR_MATERIAL); d->glColor4f(v.current_color[0], v.current_color[1], '
     'v.current_color[2], v.current_color[3]);', invalidates='enable_color_material', bitwise=True)
item('current_secondary_color', 'current', [F('GL_CURRENT_SECONDARY_COLOR', 'float', 4, [0, 0, 0, 1], norm=True)],
     'glSecondaryColor3f(v.current_secondary_color[0], v.current_secondary_color[1], v.current_secondary_color[2])',
     bitwise=True)
item('current_normal', 'current', [F('GL_CURRENT_NORMAL', 'float', 3, [0, 0, 1], norm=True)], 'glNormal3f(*)',
     bitwise=True)
item('current_fog_coord', 'current', [F('GL_CURRENT_FOG_COORD', 'float', 1, 0)], 'glFogCoordf(*)', bitwise=True)
cmd('glColor4f', 'GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha',
    'flush_after float:-2:2 float:-2:2 float:-2:2 float:-2:2', 'set_current_color(red, green, blue, alpha); color_material_follow();')
# Not in the random tests: after a 4-component color, Mesa 22's glColor3f leaves alpha
# as it was (the spec, which the tracker follows, says 1).
cmd('glColor3f', 'GLfloat red, GLfloat green, GLfloat blue', 'none',
    'set_current_color(red, green, blue, 1.0f); color_material_follow();')
cmd('glColor4fv', 'const GLfloat * c', 'flush_after fv:4:-2:2', 'set_current_color(c[0], c[1], c[2], c[3]); color_material_follow();')
cmd('glColor4ub', 'GLubyte red, GLubyte green, GLubyte blue, GLubyte alpha',
    'flush_after uint:0:255 uint:0:255 uint:0:255 uint:0:255',
    'set_current_color(ubyte_to_float(red), ubyte_to_float(green), ubyte_to_float(blue), ubyte_to_float(alpha)); color_material_follow();')
cmd('glSecondaryColor3f', 'GLfloat red, GLfloat green, GLfloat blue', 'float:-2:2 float:-2:2 float:-2:2',
    'set_current_secondary_color(red, green, blue, 1.0f);')
cmd('glNormal3f', 'GLfloat nx, GLfloat ny, GLfloat nz', 'float:-2:2 float:-2:2 float:-2:2',
    'set_current_normal(nx, ny, nz);')
cmd('glFogCoordf', 'GLfloat coord', 'float:-2:2', 'set_current_fog_coord(coord);')

item('current_index', 'current', [F('GL_CURRENT_INDEX', 'float', 1, 1)], 'glIndexf(*)', bitwise=True)
item('edge_flag', 'current', [F('GL_EDGE_FLAG', 'bool', 1, 1)], 'glEdgeFlag(*)')
cmd('glIndexf', 'GLfloat c', 'float:-3:300', 'set_current_index(c);')
# Mesa keeps the flag as a float attribute and reads it back as (value == 1.0).
cmd('glEdgeFlag', 'GLboolean flag', 'bool', 'set_edge_flag(flag == 1);')
# Texture coordinates per coordinate set, answered for the active unit (past
# GL_MAX_TEXTURE_COORDS: GL_INVALID_OPERATION). Mesa 22 takes the set from the target's
# low three bits (`target & 7`), so any target is accepted.
item('current_texture_coords', 'current_texture', [F('GL_CURRENT_TEXTURE_COORDS', 'float', 4, [0, 0, 0, 1],
                                                     fixed_function_unit='invalid_operation')],
     'glMultiTexCoord4fv(GL_TEXTURE0 + %unit, &current_texture_coords)', units='texture_coord', bitwise=True)
cmd('glTexCoord4f', 'GLfloat s_, GLfloat t_, GLfloat r_, GLfloat q_', 'float:-3:3 float:-3:3 float:-3:3 float:-3:3',
    'set_current_texture_coords(0, s_, t_, r_, q_);')
# Not in the random tests, like glColor3f: the spec (and the tracker) fill r, q with 0, 1;
# Mesa 22 does that only until its vertex state is flushed, then keeps the old r, q.
cmd('glTexCoord2f', 'GLfloat s_, GLfloat t_', 'none', 'set_current_texture_coords(0, s_, t_, 0, 1);')
cmd('glMultiTexCoord4f', 'GLenum target, GLfloat s_, GLfloat t_, GLfloat r_, GLfloat q_',
    'texture_unit float:-3:3 float:-3:3 float:-3:3 float:-3:3',
    'set_current_texture_coords(target & 7u, s_, t_, r_, q_);')
cmd('glMultiTexCoord2f', 'GLenum target, GLfloat s_, GLfloat t_', 'none',
    'set_current_texture_coords(target & 7u, s_, t_, 0, 1);')
cmd('glMultiTexCoord4fv', 'GLenum target, const GLfloat * v_', 'texture_unit fv:4:-3:3',
    'set_current_texture_coords(target & 7u, v_[0], v_[1], v_[2], v_[3]);')

# --- Current raster position (hand-written, raster_position.cpp) ----------------------
# glWindowPos{2,3}{s,i,f,d}{,v}, GL_MESA_window_pos's glWindowPos4*MESA (the ARB and MESA
# 2/3-component forms are gl.xml aliases), glRasterPos{2,3,4}{s,i,f,d}{,v}, glBitmap's
# move; GL_CURRENT_RASTER_* answered from it (Diff/Switch leave it to the stream). One
# form of each kind is in the random tests (the others are the same setter with another
# argument type: every form in them would crowd out the other commands).
RASTER_TYPES = [('s', 'GLshort'), ('i', 'GLint'), ('f', 'GLfloat'), ('d', 'GLdouble')]
RANDOM_RASTER_FORMS = {'glWindowPos2i', 'glWindowPos3f', 'glWindowPos3dv', 'glWindowPos2sv', 'glWindowPos4fMESA',
                       'glRasterPos2f', 'glRasterPos3f', 'glRasterPos4f', 'glRasterPos3iv', 'glRasterPos4dv'}


def raster_command(name, n, suffix, ctype, vector, setter, padding, window):
    # Window coordinates past the 64 x 48 drawable, z around [0, 1]; object coordinates
    # within [-2, 2], w near 1 (a vector form: every component in the x range).
    xy = '-20:80' if window else '-2:2'
    integer = suffix in ('s', 'i')
    ranges = [xy, xy] + (['0:1', '1:1'] if integer else ['-0.5:1.5' if window else '-2:2', '0.5:1.5'])
    coords = ['x', 'y', 'z', 'w'][:n]
    args = ['GLfloat(%s)' % ('v_[%d]' % i if vector else c) for i, c in enumerate(coords)] + padding
    if vector:
        params, gen = 'const %s * v_' % ctype, '%sv:%d:%s' % (suffix, n, xy)
    else:
        kind = 'int' if integer else 'float' if suffix == 'f' else 'double'
        params, gen = ', '.join('%s %s' % (ctype, c) for c in coords), ' '.join('%s:%s' % (kind, r) for r in ranges[:n])
    cmd(name, params, gen if name in RANDOM_RASTER_FORMS else 'none', '%s(%s);' % (setter, ', '.join(args)))


for n in (2, 3):
    for suffix, ctype in RASTER_TYPES:
        for vector in (False, True):
            name = 'glWindowPos%d%s%s' % (n, suffix, 'v' if vector else '')
            raster_command(name, n, suffix, ctype, vector, 'window_pos', ['0.0f', '1.0f'][n - 2:], True)
for suffix, ctype in RASTER_TYPES:
    for vector in (False, True):
        name = 'glWindowPos4%s%sMESA' % (suffix, 'v' if vector else '')
        raster_command(name, 4, suffix, ctype, vector, 'window_pos', [], True)
for n in (2, 3, 4):
    for suffix, ctype in RASTER_TYPES:
        for vector in (False, True):
            name = 'glRasterPos%d%s%s' % (n, suffix, 'v' if vector else '')
            raster_command(name, n, suffix, ctype, vector, 'raster_pos', ['0.0f', '1.0f'][n - 2:], False)
# Widths and heights of 0 or -1 (GL_INVALID_VALUE): the move without drawing (a bitmap
# given: a null one in a display list is Mesa's GL_OUT_OF_MEMORY, display_lists.py).
cmd('glBitmap', 'GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove, '
    'const GLubyte * bitmap_', 'int:-1:0 int:-1:0 float:-2:2 float:-2:2 float:-8:8 float:-8:8 ubv:1:0:255',
    'bitmap(width, height, xmove, ymove); (void)xorig; (void)yorig; (void)bitmap_;')

item('list_base', 'lists', [F('GL_LIST_BASE', 'int')], 'glListBase(*)')  # Mesa reads it as a signed int
cmd('glListBase', 'GLuint base', 'uint:0:4294967295', 'set_list_base(GLint(base)); attrib_group_set(GL_LIST_BIT);')
# Display lists (hand-written, display_lists.cpp; Mesa 22.3's dlist.c): glNewList/glEndList
# record the tracked calls Mesa compiles (display_lists.py lists those it executes at once),
# glCallList(s) replay them; GL_LIST_INDEX and GL_LIST_MODE are answered as derived
# pnames. Random calls: display_list_oracle.cpp (lists around the other random calls).
cmd('glNewList', 'GLuint list, GLenum mode', 'none', 'new_list(list, mode);')
cmd('glEndList', '', 'none', 'end_list();')
cmd('glCallList', 'GLuint list', 'none', 'call_list(list);')
cmd('glCallLists', 'GLsizei n, GLenum type, const void * lists', 'none', 'call_lists(n, type, lists);')
cmd('glDeleteLists', 'GLuint list, GLsizei range', 'none', 'delete_lists(list, range);')
# glGenLists: the child's names (GL's, or the packer's client names, which the server makes
# lists too) become empty lists, as Mesa's glGenLists makes them (glIsList answers true).
cmd('glGenLists', 'GLsizei range', 'none', 'gen_lists(range, returned);', returns='GLuint')
# Render mode, selection and feedback buffers, name stack (hand-written, render_modes.cpp:
# Context::render_mode_, answered by glGet, left to the stream by Diff/Switch: a
# destination's glRenderMode needs the application's buffer). glRenderMode returns GL's
# count. Random calls: legacy_oracle.cpp (weighted so that sequences reach GL_SELECT and
# fill the name stack; buffers that outlive the calls).
cmd('glRenderMode', 'GLenum mode', 'none', 'render_mode(mode);', returns='GLint')
cmd('glSelectBuffer', 'GLsizei size, GLuint * buffer', 'none', 'select_buffer(size, buffer);')
cmd('glFeedbackBuffer', 'GLsizei size, GLenum type, GLfloat * buffer', 'none', 'feedback_buffer(size, type, buffer);')
cmd('glInitNames', '', 'none', 'init_names();')
cmd('glPushName', 'GLuint name', 'none', 'push_name();')
cmd('glPopName', '', 'none', 'pop_name();')
cmd('glLoadName', 'GLuint name', 'none', 'load_name();')
item('client_active_texture', 'client', [F('GL_CLIENT_ACTIVE_TEXTURE', 'enum', 1, 'GL_TEXTURE0')],
     'glClientActiveTexture(*)')
# The client array enables (hand-written, client_arrays.cpp: per vertex array object).
# GL_PRIMITIVE_RESTART_NV is a client state of NV_primitive_restart (GL_PRIMITIVE_RESTART).
ENUM_LISTS['client_state_cap'] = ENUM_LISTS['untracked_cap'] + ['GL_PRIMITIVE_RESTART_NV']
cmd('glEnableClientState', 'GLenum array', 'enum:client_state_cap', 'client_state(array, true);')
cmd('glDisableClientState', 'GLenum array', 'enum:client_state_cap', 'client_state(array, false);')
# EXT_direct_state_access's per-unit forms: GL_TEXTURE_COORD_ARRAY of unit `index` only.
for name, on in (('glEnableClientStateiEXT', 'true'), ('glDisableClientStateiEXT', 'false'),
                 ('glEnableClientStateIndexedEXT', 'true'), ('glDisableClientStateIndexedEXT', 'false')):
    cmd(name, 'GLenum array, GLuint index', 'enum:client_state_cap uint:0:9', 'client_state_unit(array, index, %s);' % on)
# Sets the client arrays' enables, formats and pointers through the gl*Pointer calls it
# makes (client_arrays.cpp, legacy_arrays.cpp).
ENUM_LISTS['interleaved_format'] = ['GL_' + f for f in '''V2F V3F C4UB_V2F C4UB_V3F C3F_V3F N3F_V3F C4F_N3F_V3F
  T2F_V3F T4F_V4F T2F_C4UB_V3F T2F_C3F_V3F T2F_N3F_V3F T2F_C4F_N3F_V3F T4F_C4F_N3F_V4F'''.split()]
cmd('glInterleavedArrays', 'GLenum format, GLsizei stride, const void * pointer', 'enum:interleaved_format int:-1:64 null|offset:0:64',
    'interleaved_arrays(format, stride, pointer);')
cmd('glClientActiveTexture', 'GLenum texture', 'texture_unit', '''
  if (texture < GL_TEXTURE0 || texture - GL_TEXTURE0 >= GLuint(limits_.max_texture_units))
    return error(GL_INVALID_ENUM);
  set_client_active_texture(texture);''')

# --- Bindings -------------------------------------------------------------------------
# --- Transform feedback object and indexed buffer bindings ------------------------------
# The indexed transform feedback bindings belong to the bound transform feedback object:
# Context keeps those of unbound objects (switch_transform_feedback_object) and loads
# them on glBindTransformFeedback. Binding another object changes every indexed binding
# in the destination, so emitting it invalidates them (Diff/Switch then restore all).
item('transform_feedback_binding', 'transform_feedback_object', [F('GL_TRANSFORM_FEEDBACK_BINDING', 'uint')],
     'glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, *)', invalidates='transform_feedback_buffer_slot')
ENUM_LISTS['transform_feedback_target'] = ['GL_TRANSFORM_FEEDBACK']
cmd('glBindTransformFeedback', 'GLenum target, GLuint id', 'enum:transform_feedback_target name:transform_feedback', '''
  if (target != GL_TRANSFORM_FEEDBACK) return error(GL_INVALID_ENUM);
  switch_transform_feedback_object(id);''')

# (unit kind, target, binding count, offset alignment, size alignment) of the indexed
# binding points. Their items come before the generic bindings': glBindBufferBase/Range
# set the generic binding too, so emitting one invalidates it.
BUFFER_SLOTS = [
    ('uniform_buffer', 'GL_UNIFORM_BUFFER', 'limits_.max_uniform_buffer_bindings',
     'limits_.uniform_buffer_offset_alignment', '1'),
    ('shader_storage_buffer', 'GL_SHADER_STORAGE_BUFFER', 'limits_.max_shader_storage_buffer_bindings',
     'limits_.shader_storage_buffer_offset_alignment', '1'),
    ('atomic_counter_buffer', 'GL_ATOMIC_COUNTER_BUFFER', 'limits_.max_atomic_counter_buffer_bindings', '4', '1'),
    ('transform_feedback_buffer', 'GL_TRANSFORM_FEEDBACK_BUFFER', 'limits_.max_transform_feedback_buffers', '4', '4'),
]
ENUM_LISTS['indexed_buffer_target'] = [t for _, t, _, _, _ in BUFFER_SLOTS]
base_cases, range_cases = [], []
for kind, target, limit, offset_align, size_align in BUFFER_SLOTS:
    slot = kind + '_slot'
    b, o, z = 'v.%s_slot_binding[unit][0]' % kind, 'v.%s_slot_start[unit][0]' % kind, 'v.%s_slot_size[unit][0]' % kind
    item(slot, kind + '_slots',
         [F(target + '_BINDING', 'uint', id=kind + '_slot_binding', plain=False, indexed=True),
          F(target + '_START', 'int64', id=kind + '_slot_start', plain=False, indexed=True),
          F(target + '_SIZE', 'int64', id=kind + '_slot_size', plain=False, indexed=True)],
         'code:(void)cursor; if (%s == 0 && %s == 0) d->glBindBufferBase(%s, unit, %s); '
         'else d->glBindBufferRange(%s, unit, %s, GLintptr(%s), GLsizeiptr(%s));' % (o, z, target, b, target, b, o, z),
         units=kind, invalidates=target[3:].lower() + '_binding')
    generic = 'set_%s_binding(buffer);' % target[3:].lower()
    if kind == 'transform_feedback_buffer':  # the slot holds a live object now (buffer_objects.cpp)
        generic += '\n      feedback_slot_bound(index);'
    base_cases.append('''    case %s:
      if (index >= GLuint(%s)) return error(GL_INVALID_VALUE);
      set_%s(index, buffer, 0, 0);
      %s
      return;''' % (target, limit, slot, generic))
    # Offsets (and transform feedback sizes) must be aligned even for buffer 0. Mesa
    # reads a zero buffer's range back as 0, 0, and a negative offset (which it does not
    # refuse when aligned) as 0, except for transform feedback, whose object keeps the
    # range as given (and refuses a negative offset).
    kept = 'GLint64(offset), GLint64(size)' if kind == 'transform_feedback_buffer' else \
        'buffer ? std::max<GLint64>(offset, 0) : 0, buffer ? GLint64(size) : 0'
    range_cases.append('''    case %s:
      if (index >= GLuint(%s)) return error(GL_INVALID_VALUE);
      if (offset %% (%s) != 0 || size %% (%s) != 0%s) return error(GL_INVALID_VALUE);
      set_%s(index, buffer, %s);
      %s
      return;''' % (target, limit, offset_align, size_align,
                    ' || offset < 0' if kind == 'transform_feedback_buffer' else '', slot, kept, generic))
cmd('glBindBufferBase', 'GLenum target, GLuint index, GLuint buffer', 'enum:indexed_buffer_target uint:0:20 name:buffer', '''
  bind_buffer_object(buffer);  // Mesa makes the object before it checks the target
  switch (target) {
%s
    default: return error(GL_INVALID_ENUM);
  }''' % '\n'.join(base_cases))
# Mesa 22's order: a buffer's size, the target, then index and alignment. Only transform
# feedback refuses a negative offset.
cmd('glBindBufferRange', 'GLenum target, GLuint index, GLuint buffer, GLintptr offset, GLsizeiptr size',
    'enum:indexed_buffer_target uint:0:20 name:buffer int:-8:70|aligned:16:-1:6 int:-4:100|aligned:16:0:8', '''
  bind_buffer_object(buffer);  // Mesa makes the object before it checks anything
  if (buffer != 0 && size <= 0) return error(GL_INVALID_VALUE);
  if (!is_indexed_buffer_target(target)) return error(GL_INVALID_ENUM);
  switch (target) {
%s
    default: return error(GL_INVALID_ENUM);
  }''' % '\n'.join(range_cases))

BUFFER_TARGETS = [  # (target, binding pname)
    ('GL_ARRAY_BUFFER', 'GL_ARRAY_BUFFER_BINDING'),
    ('GL_COPY_READ_BUFFER', 'GL_COPY_READ_BUFFER_BINDING'),
    ('GL_COPY_WRITE_BUFFER', 'GL_COPY_WRITE_BUFFER_BINDING'),
    ('GL_DISPATCH_INDIRECT_BUFFER', 'GL_DISPATCH_INDIRECT_BUFFER_BINDING'),
    ('GL_DRAW_INDIRECT_BUFFER', 'GL_DRAW_INDIRECT_BUFFER_BINDING'),
    ('GL_PIXEL_PACK_BUFFER', 'GL_PIXEL_PACK_BUFFER_BINDING'),
    ('GL_PIXEL_UNPACK_BUFFER', 'GL_PIXEL_UNPACK_BUFFER_BINDING'),
    ('GL_QUERY_BUFFER', 'GL_QUERY_BUFFER_BINDING'),
    ('GL_SHADER_STORAGE_BUFFER', 'GL_SHADER_STORAGE_BUFFER_BINDING'),
    ('GL_TEXTURE_BUFFER', 'GL_TEXTURE_BUFFER_BINDING'),
    ('GL_TRANSFORM_FEEDBACK_BUFFER', 'GL_TRANSFORM_FEEDBACK_BUFFER_BINDING'),
    ('GL_UNIFORM_BUFFER', 'GL_UNIFORM_BUFFER_BINDING'),
    ('GL_ATOMIC_COUNTER_BUFFER', 'GL_ATOMIC_COUNTER_BUFFER_BINDING'),
    ('GL_PARAMETER_BUFFER', 'GL_PARAMETER_BUFFER_BINDING'),
]
# Valid targets whose binding is not tracked yet: the element array buffer is vertex
# array object state; AMD_pinned_memory's target has no query.
UNTRACKED_BUFFER_TARGETS = ['GL_ELEMENT_ARRAY_BUFFER', 'GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD']
ENUM_LISTS['buffer_target'] = [t for t, _ in BUFFER_TARGETS] + UNTRACKED_BUFFER_TARGETS
for target, pname in BUFFER_TARGETS:
    item(pname[3:].lower(), 'buffer_binding', [F(pname, 'uint', id=pname[3:].lower())], 'glBindBuffer(%s, *)' % target)
cmd('glBindBuffer', 'GLenum target, GLuint buffer', 'enum:buffer_target name:buffer', '''
  if (is_buffer_target(target)) bind_buffer_object(buffer);  // Mesa: the target first
  switch (target) {
%s
%s
    default: return error(GL_INVALID_ENUM);
  }''' % ('\n'.join('    case %s: set_%s(buffer); return;' % (t, p[3:].lower()) for t, p in BUFFER_TARGETS),
         # The element array buffer is the bound vertex array object's (vertex_arrays.cpp).
         '\n'.join('    case %s: %sreturn;' % (t, 'bind_element_array_buffer(buffer); ' * (t == 'GL_ELEMENT_ARRAY_BUFFER'))
                   for t in UNTRACKED_BUFFER_TARGETS)))

# Buffer objects (buffer_objects.cpp, as Mesa 22.3's bufferobj.c): names, size, usage,
# storage flags, immutability and the map state, per share group; answered by
# glGet{,Named}BufferParameter{iv,i64v} and glIsBuffer. Contents are not state (the data
# pointers are null in the random tests). The element array buffer is the bound vertex
# array's (vertex_arrays.cpp). AMD_pinned_memory's binding is not kept: a call through it
# makes the objects opaque (their queries go to GL) and its errors are GL's, so the
# random tests never name that target.
ENUM_LISTS['unattributed_buffer_target'] = ['GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD']
ENUM_LISTS['buffer_usage'] = ['GL_' + n for n in
                              'STREAM_DRAW STREAM_READ STREAM_COPY STATIC_DRAW STATIC_READ STATIC_COPY '
                              'DYNAMIC_DRAW DYNAMIC_READ DYNAMIC_COPY'.split()]
ENUM_LISTS['buffer_access'] = ['GL_READ_ONLY', 'GL_WRITE_ONLY', 'GL_READ_WRITE']
BUFFER_TARGET_GEN = 'enum:buffer_target:unattributed_buffer_target'
# Storage flags and map access bits: mostly valid combinations, now and then any bits.
STORAGE_FLAGS_GEN = 'uint:0:3|uint:256:259|uint:320:323|uint:448:451|uint:192:195|uint:512:963|uint:0:2047'
MAP_ACCESS_GEN = 'uint:1:3|uint:1:63|uint:65:67|uint:193:195|uint:0:255|uint:0:4096'
BUFFER_SIZE_GEN = 'int:-2:200|int:0:0'
# New names (the tests' pools are fixed): StateBuffers.* tests them.
cmd('glGenBuffers', 'GLsizei n, GLuint * buffers', 'none', 'if (n < 0) error(GL_INVALID_VALUE);', child_first=True)
cmd('glCreateBuffers', 'GLsizei n, GLuint * buffers', 'none', 'create_buffers(n, buffers);', child_first=True)
cmd('glDeleteBuffers', 'GLsizei n, const GLuint * buffers', 'int:-1:4 names:buffer', 'delete_buffers(n, buffers);')
cmd('glBufferData', 'GLenum target, GLsizeiptr size, const void * data, GLenum usage',
    BUFFER_TARGET_GEN + ' ' + BUFFER_SIZE_GEN + ' null enum:buffer_usage',
    'buffer_data(buffer_of_target(target), size, usage);')
cmd('glNamedBufferData', 'GLuint buffer, GLsizeiptr size, const void * data, GLenum usage',
    'any_name:buffer ' + BUFFER_SIZE_GEN + ' null enum:buffer_usage', 'buffer_data(buffer_of_name(buffer), size, usage);')
cmd('glBufferStorage', 'GLenum target, GLsizeiptr size, const void * data, GLbitfield flags',
    BUFFER_TARGET_GEN + ' ' + BUFFER_SIZE_GEN + ' null ' + STORAGE_FLAGS_GEN,
    'buffer_storage(buffer_of_target(target), size, flags);')
cmd('glNamedBufferStorage', 'GLuint buffer, GLsizeiptr size, const void * data, GLbitfield flags',
    'any_name:buffer ' + BUFFER_SIZE_GEN + ' null ' + STORAGE_FLAGS_GEN,
    'buffer_storage(buffer_of_name(buffer), size, flags);')
# glMapBuffer checks the access before the target (Mesa's order).
cmd('glMapBuffer', 'GLenum target, GLenum access', BUFFER_TARGET_GEN + ' enum:buffer_access', '''
  const GLbitfield flags = map_access_flags(access);
  if (!flags) return error(GL_INVALID_ENUM);
  BufferObject* o = buffer_of_target(target);
  map_buffer_range(o, 0, o ? GLsizeiptr(o->size) : 0, flags);  // the whole buffer''', returns='void *')
cmd('glMapNamedBuffer', 'GLuint buffer, GLenum access', 'any_name:buffer enum:buffer_access', '''
  const GLbitfield flags = map_access_flags(access);
  if (!flags) return error(GL_INVALID_ENUM);
  BufferObject* o = buffer_of_name(buffer);
  map_buffer_range(o, 0, o ? GLsizeiptr(o->size) : 0, flags);  // the whole buffer''', returns='void *')
cmd('glMapBufferRange', 'GLenum target, GLintptr offset, GLsizeiptr length, GLbitfield access',
    BUFFER_TARGET_GEN + ' int:-4:100|int:0:0 int:-4:200 ' + MAP_ACCESS_GEN,
    'map_buffer_range(buffer_of_target(target), offset, length, access);', returns='void *')
cmd('glMapNamedBufferRange', 'GLuint buffer, GLintptr offset, GLsizeiptr length, GLbitfield access',
    'any_name:buffer int:-4:100|int:0:0 int:-4:200 ' + MAP_ACCESS_GEN,
    'map_buffer_range(buffer_of_name(buffer), offset, length, access);', returns='void *')
cmd('glUnmapBuffer', 'GLenum target', BUFFER_TARGET_GEN, 'unmap_buffer(buffer_of_target(target));',
    returns='GLboolean')
cmd('glUnmapNamedBuffer', 'GLuint buffer', 'any_name:buffer', 'unmap_buffer(buffer_of_name(buffer));',
    returns='GLboolean')

TEXTURE_TARGETS = [  # (target, binding pname)
    ('GL_TEXTURE_1D', 'GL_TEXTURE_BINDING_1D'), ('GL_TEXTURE_2D', 'GL_TEXTURE_BINDING_2D'),
    ('GL_TEXTURE_3D', 'GL_TEXTURE_BINDING_3D'), ('GL_TEXTURE_1D_ARRAY', 'GL_TEXTURE_BINDING_1D_ARRAY'),
    ('GL_TEXTURE_2D_ARRAY', 'GL_TEXTURE_BINDING_2D_ARRAY'), ('GL_TEXTURE_RECTANGLE', 'GL_TEXTURE_BINDING_RECTANGLE'),
    ('GL_TEXTURE_CUBE_MAP', 'GL_TEXTURE_BINDING_CUBE_MAP'),
    ('GL_TEXTURE_CUBE_MAP_ARRAY', 'GL_TEXTURE_BINDING_CUBE_MAP_ARRAY'),
    ('GL_TEXTURE_BUFFER', 'GL_TEXTURE_BINDING_BUFFER'),
    ('GL_TEXTURE_2D_MULTISAMPLE', 'GL_TEXTURE_BINDING_2D_MULTISAMPLE'),
    ('GL_TEXTURE_2D_MULTISAMPLE_ARRAY', 'GL_TEXTURE_BINDING_2D_MULTISAMPLE_ARRAY'),
]
ENUM_LISTS['texture_target'] = [t for t, _ in TEXTURE_TARGETS]
for target, pname in TEXTURE_TARGETS:
    item(pname[3:].lower(), 'texture_binding', [F(pname, 'uint')], 'glBindTexture(%s, *)' % target, units='texture')
item('sampler_binding', 'texture_binding', [F('GL_SAMPLER_BINDING', 'uint')], 'glBindSampler(%unit, *)', units='texture')
# Image units (image_units.cpp, as Mesa 22.3's shaderimage.c). Answered by glGet*i_v only;
# glBindImageTexture(unit, 0, ...) leaves them as they start (access GL_READ_ONLY, GL_R8).
item('image_unit', 'image_units',
     [F('GL_IMAGE_BINDING_NAME', 'uint', plain=False, indexed=True),
      F('GL_IMAGE_BINDING_LEVEL', 'int', plain=False, indexed=True),
      F('GL_IMAGE_BINDING_LAYERED', 'bool', plain=False, indexed=True),
      F('GL_IMAGE_BINDING_LAYER', 'int', plain=False, indexed=True),
      F('GL_IMAGE_BINDING_ACCESS', 'enum', 1, 'GL_READ_ONLY', plain=False, indexed=True),
      F('GL_IMAGE_BINDING_FORMAT', 'enum', 1, 'GL_R8', plain=False, indexed=True)],
     'glBindImageTexture(%unit, *)', units='image_unit')
ENUM_LISTS['image_access'] = ['GL_' + e for e in 'READ_ONLY WRITE_ONLY READ_WRITE'.split()]
# Mesa's _mesa_is_shader_image_format_supported on desktop GL (GL 4.2's table 8.33).
ENUM_LISTS['image_format'] = ['GL_' + e for e in ('RGBA32F RGBA16F RG32F RG16F R11F_G11F_B10F R32F R16F RGBA32UI RGBA16UI RGB10_A2UI '
                              'RGBA8UI RG32UI RG16UI RG8UI R32UI R16UI R8UI RGBA32I RGBA16I RGBA8I RG32I RG16I '
                              'RG8I R32I R16I R8I RGBA16 RGB10_A2 RGBA8 RG16 RG8 R16 R8 RGBA16_SNORM RGBA8_SNORM '
                              'RG16_SNORM RG8_SNORM R16_SNORM R8_SNORM').split()]
cmd('glBindImageTexture', 'GLuint unit, GLuint texture, GLint level, GLboolean layered, GLint layer, GLenum access, '
    'GLenum format', 'uint:0:200 name:texture int:-1:3 bool int:-1:3 enum:image_access enum:image_format',
    'bind_image_texture(unit, texture, level, layered, layer, access, format);')
# Restored last by Diff itself (the per-unit items above select units as they go).
item('active_texture', 'texture', [F('GL_ACTIVE_TEXTURE', 'enum', 1, 'GL_TEXTURE0')], '')
# Texture objects (texture_objects.cpp): a name keeps the target of its first binding
# (GL_INVALID_OPERATION for another). The random calls bind names of the target's pool
# (Diff does not delete objects in a destination, where a name bound to another target
# would stay so; StateTextures.* tests the error).
cmd('glBindTexture', 'GLenum target, GLuint texture', 'enum:texture_target name:texture', '''
  const unsigned unit = active_unit();
  if (texture_target_index(target) < 0) return error(GL_INVALID_ENUM);
  if (!bind_texture_object(target, texture)) return;
  switch (target) {
%s
    default: return error(GL_INVALID_ENUM);
  }''' % '\n'.join('    case %s: set_%s(unit, texture); return;' % (t, p[3:].lower()) for t, p in TEXTURE_TARGETS))
# Generated names exist (as objects without a target, Mesa's Target 0) until bound: their
# first binding gives multisample textures their own defaults, which a name never
# generated does not get. Not in the random tests (new names): StateTextures.*.
cmd('glGenTextures', 'GLsizei n, GLuint * textures', 'none', 'gen_textures(n, textures);', child_first=True)
# glCreateTextures: objects at once, with their target (a binding to another target is
# GL_INVALID_OPERATION). New names: StateTextures.CreatedTextures*.
cmd('glCreateTextures', 'GLenum target, GLsizei n, GLuint * textures', 'none', 'create_textures(target, n, textures);',
    child_first=True)
cmd('glDeleteTextures', 'GLsizei n, const GLuint * textures', 'int:-1:4 names:texture', 'delete_textures(n, textures);')
# Texture parameters (texture_objects.cpp): the targets glTexParameter takes, and some it
# refuses; the settable pnames, and some only glGetTexParameter takes. Values are drawn
# per pname (RandomArgs::tex_param_value: mostly valid, sometimes any enum or number).
ENUM_LISTS['tex_parameter_target'] = [t for t, _ in TEXTURE_TARGETS] + [
    'GL_PROXY_TEXTURE_2D', 'GL_TEXTURE_CUBE_MAP_POSITIVE_X']
ENUM_LISTS['tex_parameter_pname'] = ['GL_' + n for n in '''TEXTURE_MIN_FILTER TEXTURE_MAG_FILTER TEXTURE_WRAP_S
  TEXTURE_WRAP_T TEXTURE_WRAP_R TEXTURE_BORDER_COLOR TEXTURE_PRIORITY TEXTURE_MIN_LOD TEXTURE_MAX_LOD
  TEXTURE_BASE_LEVEL TEXTURE_MAX_LEVEL TEXTURE_MAX_ANISOTROPY TEXTURE_LOD_BIAS GENERATE_MIPMAP TEXTURE_COMPARE_MODE
  TEXTURE_COMPARE_FUNC DEPTH_TEXTURE_MODE DEPTH_STENCIL_TEXTURE_MODE TEXTURE_SWIZZLE_R TEXTURE_SWIZZLE_G
  TEXTURE_SWIZZLE_B TEXTURE_SWIZZLE_A TEXTURE_SWIZZLE_RGBA TEXTURE_SRGB_DECODE_EXT TEXTURE_REDUCTION_MODE_ARB
  TEXTURE_CUBE_MAP_SEAMLESS TEXTURE_TILING_EXT TEXTURE_RESIDENT TEXTURE_IMMUTABLE_FORMAT TEXTURE_SPARSE_ARB
  TEXTURE_TARGET'''.split()]
for suffix, ctype in [('f', 'GLfloat param'), ('i', 'GLint param'), ('fv', 'const GLfloat * params'),
                      ('iv', 'const GLint * params'), ('Iiv', 'const GLint * params'),
                      ('Iuiv', 'const GLuint * params')]:
    value = 'texparam_value' if suffix in ('f', 'i') else 'texparam_vector'
    arg = 'param' if suffix in ('f', 'i') else 'params'
    ref = '&param' if suffix in ('f', 'i') else 'params'
    cmd('glTexParameter' + suffix, 'GLenum target, GLenum pname, ' + ctype,
        'enum:tex_parameter_target enum:tex_parameter_pname ' + value,
        'tex_parameter(texture_of_target(target), pname, TexParamForm::%s, %s, false);' % (suffix, ref))
    cmd('glTextureParameter' + suffix, 'GLuint texture, GLenum pname, ' + ctype,
        'any_name:texture enum:tex_parameter_pname ' + value,
        'tex_parameter(texture_of_name(texture), pname, TexParamForm::%s, %s, true);' % (suffix, ref))
# Level images (texture_levels.cpp): glTexImage* and glTexStorage* are applied where the
# tracker knows Mesa accepts them (listed formats, small sizes); any other call makes its
# level unknown (glTexStorage*: the object opaque) and leaves the error to GL. Not in the
# random tests (their errors are partly GL's): StateTextureLevels.*.
cmd('glTexImage1D', 'GLenum target, GLint level, GLint internalformat, GLsizei width, GLint border, GLenum format, '
    'GLenum type, const void * pixels', 'none',
    'tex_image(1, target, level, internalformat, width, 1, 1, border, format, type);')
cmd('glTexImage2D', 'GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLint border, '
    'GLenum format, GLenum type, const void * pixels', 'none',
    'tex_image(2, target, level, internalformat, width, height, 1, border, format, type);')
cmd('glTexImage3D', 'GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, '
    'GLsizei depth, GLint border, GLenum format, GLenum type, const void * pixels', 'none',
    'tex_image(3, target, level, internalformat, width, height, depth, border, format, type);')
for dims, params in [(1, 'GLenum target, GLsizei levels, GLenum internalformat, GLsizei width'),
                     (2, 'GLenum target, GLsizei levels, GLenum internalformat, GLsizei width, GLsizei height'),
                     (3, 'GLenum target, GLsizei levels, GLenum internalformat, GLsizei width, GLsizei height, '
                         'GLsizei depth')]:
    sizes = ['width', 'height', 'depth'][:dims] + ['1'] * (3 - dims)
    cmd('glTexStorage%dD' % dims, params, 'none',
        'tex_storage_bound(%d, target, levels, internalformat, %s);' % (dims, ', '.join(sizes)))
    cmd('glTextureStorage%dD' % dims, params.replace('GLenum target', 'GLuint texture'), 'none',
        'tex_storage_named(%d, texture, levels, internalformat, %s);' % (dims, ', '.join(sizes)))
# Level-changing calls the tracker does not apply: their levels (the object's, for
# mipmap generation) go to GL from then on.
for name, params in [('glTexStorage2DMultisample', 'GLenum target, GLsizei samples, GLenum internalformat, '
                                                   'GLsizei width, GLsizei height, GLboolean fixedsamplelocations'),
                     ('glTexStorage3DMultisample', 'GLenum target, GLsizei samples, GLenum internalformat, '
                                                   'GLsizei width, GLsizei height, GLsizei depth, '
                                                   'GLboolean fixedsamplelocations')]:
    cmd(name, params, 'none', 'texture_levels_unknown_bound(target); if (TextureObject* o = level_object(target)) '
        'o->opaque = true;')
    cmd(name.replace('glTexStorage', 'glTextureStorage'), params.replace('GLenum target', 'GLuint texture'), 'none',
        'texture_storage_named(texture);')
for name, params in [
        ('glTexImage2DMultisample', 'GLenum target, GLsizei samples, GLenum internalformat, GLsizei width, '
                                    'GLsizei height, GLboolean fixedsamplelocations'),
        ('glTexImage3DMultisample', 'GLenum target, GLsizei samples, GLenum internalformat, GLsizei width, '
                                    'GLsizei height, GLsizei depth, GLboolean fixedsamplelocations'),
        ('glCompressedTexImage1D', 'GLenum target, GLint level, GLenum internalformat, GLsizei width, GLint border, '
                                   'GLsizei imageSize, const void * data'),
        ('glCompressedTexImage2D', 'GLenum target, GLint level, GLenum internalformat, GLsizei width, '
                                   'GLsizei height, GLint border, GLsizei imageSize, const void * data'),
        ('glCompressedTexImage3D', 'GLenum target, GLint level, GLenum internalformat, GLsizei width, '
                                   'GLsizei height, GLsizei depth, GLint border, GLsizei imageSize, const void * data'),
        ('glCopyTexImage1D', 'GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, '
                             'GLint border'),
        ('glCopyTexImage2D', 'GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width, '
                             'GLsizei height, GLint border'),
        ('glGenerateMipmap', 'GLenum target')]:
    cmd(name, params, 'none', 'texture_levels_unknown_bound(target);')
cmd('glGenerateTextureMipmap', 'GLuint texture', 'none', 'texture_levels_unknown_named(texture);')
cmd('glTextureView', 'GLuint texture, GLenum target, GLuint origtexture, GLenum internalformat, GLuint minlevel, '
    'GLuint numlevels, GLuint minlayer, GLuint numlayers', 'none', 'texture_storage_named(texture);')
cmd('glBindSampler', 'GLuint unit, GLuint sampler', 'uint:0:200 name:sampler', '''
  if (unit >= GLuint(limits_.max_combined_texture_image_units)) return error(GL_INVALID_VALUE);
  set_sampler_binding(unit, sampler);''')
cmd('glActiveTexture', 'GLenum texture', 'texture_unit', '''
  if (texture < GL_TEXTURE0 || texture - GL_TEXTURE0 >= GLuint(limits_.max_combined_texture_image_units))
    return error(GL_INVALID_ENUM);
  set_active_texture(texture);''')
# The multi-binds (ARB_multi_bind), unit-binds and the deletes of bound samplers,
# pipelines and transform feedback objects (multi_binds.cpp, as Mesa 22.3). Not in the
# random tests (their names depend on objects): StateMultiBinds.* against OSMesa.
cmd('glBindTextures', 'GLuint first, GLsizei count, const GLuint * textures', 'none',
    'bind_textures(first, count, textures);')
cmd('glBindTextureUnit', 'GLuint unit, GLuint texture', 'none', 'bind_texture_unit(unit, texture);')
cmd('glBindMultiTextureEXT', 'GLenum texunit, GLenum target, GLuint texture', 'none',
    'bind_multi_texture(texunit, target, texture);')
cmd('glBindSamplers', 'GLuint first, GLsizei count, const GLuint * samplers', 'none',
    'bind_samplers(first, count, samplers);')
cmd('glDeleteSamplers', 'GLsizei count, const GLuint * samplers', 'none', 'delete_samplers(count, samplers);')
cmd('glBindImageTextures', 'GLuint first, GLsizei count, const GLuint * textures', 'none',
    'bind_image_textures(first, count, textures);')
cmd('glBindBuffersBase', 'GLenum target, GLuint first, GLsizei count, const GLuint * buffers', 'none',
    'bind_buffers(target, first, count, buffers, nullptr, nullptr, false);')
cmd('glBindBuffersRange', 'GLenum target, GLuint first, GLsizei count, const GLuint * buffers, '
    'const GLintptr * offsets, const GLsizeiptr * sizes', 'none',
    'bind_buffers(target, first, count, buffers, offsets, sizes, true);')
cmd('glDeleteProgramPipelines', 'GLsizei n, const GLuint * pipelines', 'none', 'delete_program_pipelines(n, pipelines);')
cmd('glDeleteTransformFeedbacks', 'GLsizei n, const GLuint * ids', 'none', 'delete_transform_feedbacks(n, ids);')

item('vertex_array_binding', 'object_binding', [F('GL_VERTEX_ARRAY_BINDING', 'uint')], 'glBindVertexArray(*)')
# One item: Mesa ignores glBindProgramPipeline while a program is in use (see below), so
# the pipeline is restored with no program installed.
item('program_binding', 'object_binding', [F('GL_CURRENT_PROGRAM', 'uint'), F('GL_PROGRAM_PIPELINE_BINDING', 'uint')],
     'code:d->glUseProgram(0); d->glBindProgramPipeline(v.program_pipeline_binding[0]); '
     'if (v.current_program[0]) d->glUseProgram(v.current_program[0]);')
item('renderbuffer_binding', 'object_binding', [F('GL_RENDERBUFFER_BINDING', 'uint')],
     'glBindRenderbuffer(GL_RENDERBUFFER, *)')
item('draw_framebuffer_binding', 'object_binding', [F('GL_DRAW_FRAMEBUFFER_BINDING', 'uint')],
     'glBindFramebuffer(GL_DRAW_FRAMEBUFFER, *)')
item('read_framebuffer_binding', 'object_binding', [F('GL_READ_FRAMEBUFFER_BINDING', 'uint')],
     'glBindFramebuffer(GL_READ_FRAMEBUFFER, *)')
ENUM_LISTS['framebuffer_target'] = ['GL_FRAMEBUFFER', 'GL_DRAW_FRAMEBUFFER', 'GL_READ_FRAMEBUFFER']
ENUM_LISTS['renderbuffer_target'] = ['GL_RENDERBUFFER']
# Object names are not validated yet (no object tracking): the tests bind names they made.
# glBindVertexArray takes only names glGenVertexArrays made (vertex_arrays.cpp).
cmd('glBindVertexArray', 'GLuint array', 'name:vertex_array', '''
  if (!bind_vertex_array_object(array)) return;
  set_vertex_array_binding(array);''')
cmd('glUseProgram', 'GLuint program', 'name:program', 'use_program(program);')
# Mesa 22 skips the bind of the pipeline in effect (multi_binds.cpp).
cmd('glBindProgramPipeline', 'GLuint pipeline', 'name:pipeline', 'bind_program_pipeline(pipeline);')
cmd('glBindRenderbuffer', 'GLenum target, GLuint renderbuffer', 'enum:renderbuffer_target name:renderbuffer', '''
  if (target != GL_RENDERBUFFER) return error(GL_INVALID_ENUM);
  bind_renderbuffer_object(renderbuffer);  // framebuffer_objects.cpp: any name, made at its first binding
  set_renderbuffer_binding(renderbuffer);''')
cmd('glBindFramebuffer', 'GLenum target, GLuint framebuffer', 'enum:framebuffer_target name:framebuffer', '''
  if (!is_framebuffer_target(target)) return error(GL_INVALID_ENUM);
  bind_framebuffer_object(framebuffer);
  if (target != GL_READ_FRAMEBUFFER) set_draw_framebuffer_binding(framebuffer);
  if (target != GL_DRAW_FRAMEBUFFER) set_read_framebuffer_binding(framebuffer);''')

# --- Framebuffer and renderbuffer objects (framebuffer_objects.cpp, as Mesa 22.3's
# fbobject.c): which names are objects, and framebuffers' default parameters. Attachments,
# draw/read buffers and renderbuffer storage are not followed (their queries go to GL).
# New names (the tests' pools are fixed): StateFramebuffers.* tests them.
cmd('glCreateFramebuffers', 'GLsizei n, GLuint * framebuffers', 'none', 'create_framebuffers(n, framebuffers);',
    child_first=True)
cmd('glCreateRenderbuffers', 'GLsizei n, GLuint * renderbuffers', 'none', 'create_renderbuffers(n, renderbuffers);',
    child_first=True)
cmd('glDeleteFramebuffers', 'GLsizei n, const GLuint * framebuffers', 'int:-1:2 names:framebuffer',
    'delete_framebuffers(n, framebuffers);')
cmd('glDeleteRenderbuffers', 'GLsizei n, const GLuint * renderbuffers', 'int:-1:2 names:renderbuffer',
    'delete_renderbuffers(n, renderbuffers);')
ENUM_LISTS['framebuffer_parameter'] = ['GL_' + n for n in '''FRAMEBUFFER_DEFAULT_WIDTH FRAMEBUFFER_DEFAULT_HEIGHT
  FRAMEBUFFER_DEFAULT_LAYERS FRAMEBUFFER_DEFAULT_SAMPLES FRAMEBUFFER_DEFAULT_FIXED_SAMPLE_LOCATIONS
  FRAMEBUFFER_FLIP_Y_MESA FRAMEBUFFER_PROGRAMMABLE_SAMPLE_LOCATIONS_ARB'''.split()]
FB_PARAM_GEN = 'int:-2:6|int:2046:2050|int:16383:16385'
cmd('glFramebufferParameteri', 'GLenum target, GLenum pname, GLint param',
    'enum:framebuffer_target enum:framebuffer_parameter ' + FB_PARAM_GEN,
    'framebuffer_parameteri_target(target, pname, param);')
cmd('glNamedFramebufferParameteri', 'GLuint framebuffer, GLenum pname, GLint param',
    'any_name:framebuffer enum:framebuffer_parameter ' + FB_PARAM_GEN,
    'framebuffer_parameteri_named(framebuffer, pname, param);')
# Renderbuffer storage (renderbuffer_storage.cpp): followed for the formats of
# kRenderbufferFormats without multisampling (only those here: the others make the object
# opaque, their errors GL's); widths around GL_MAX_RENDERBUFFER_SIZE, heights small (no
# storage that may not fit in memory).
ENUM_LISTS['renderbuffer_format'] = ['GL_' + n for n in '''RGBA RGB RGBA8 RGB8 RGBA4 RGB5_A1 RGB565 RGB10_A2
  RGBA16F RGBA32F R8 RG8 R16F R32F R11F_G11F_B10F SRGB8_ALPHA8 RGBA8UI RGBA16I R32UI DEPTH_COMPONENT
  DEPTH_COMPONENT16 DEPTH_COMPONENT24 DEPTH_COMPONENT32 DEPTH_COMPONENT32F DEPTH_STENCIL DEPTH24_STENCIL8
  DEPTH32F_STENCIL8 STENCIL_INDEX8'''.split()]
RB_SIZE_GEN = 'int:-1:64|int:16384:16385 int:-1:64|int:16385:16385'
cmd('glRenderbufferStorage', 'GLenum target, GLenum internalformat, GLsizei width, GLsizei height',
    'enum:renderbuffer_target only:renderbuffer_format ' + RB_SIZE_GEN,
    'renderbuffer_storage_plain(target, internalformat, width, height);')
cmd('glRenderbufferStorageMultisample', 'GLenum target, GLsizei samples, GLenum internalformat, GLsizei width, GLsizei height',
    'enum:renderbuffer_target int:-1:0 only:renderbuffer_format ' + RB_SIZE_GEN,
    'renderbuffer_storage_target(target, internalformat, samples, width, height);')
cmd('glNamedRenderbufferStorage', 'GLuint renderbuffer, GLenum internalformat, GLsizei width, GLsizei height',
    'any_name:renderbuffer only:renderbuffer_format ' + RB_SIZE_GEN,
    'named_renderbuffer_storage_plain(renderbuffer, internalformat, width, height);')
cmd('glNamedRenderbufferStorageMultisample',
    'GLuint renderbuffer, GLsizei samples, GLenum internalformat, GLsizei width, GLsizei height',
    'any_name:renderbuffer int:-1:0 only:renderbuffer_format ' + RB_SIZE_GEN,
    'renderbuffer_storage_named(renderbuffer, internalformat, samples, width, height);')
# Draw and read buffers per framebuffer (framebuffer_buffers.cpp, as Mesa 22.3's
# buffers.c); glGet(GL_DRAW_BUFFERi, GL_READ_BUFFER) answers the bound framebuffers'.
# Object state: Diff/Switch leave it to the stream.
ENUM_LISTS['color_buffer'] = ['GL_' + n for n in '''NONE FRONT BACK LEFT RIGHT FRONT_AND_BACK FRONT_LEFT FRONT_RIGHT
  BACK_LEFT BACK_RIGHT AUX0 AUX3 COLOR_ATTACHMENT0 COLOR_ATTACHMENT1 COLOR_ATTACHMENT2 COLOR_ATTACHMENT3
  COLOR_ATTACHMENT4 COLOR_ATTACHMENT5 COLOR_ATTACHMENT6 COLOR_ATTACHMENT7 COLOR_ATTACHMENT8
  COLOR_ATTACHMENT31'''.split()]
# glDrawBuffers' entries: mostly what a framebuffer object takes (distinct attachments
# are likely), and the default framebuffer's and the refused ones.
ENUM_LISTS['draw_buffers_entry'] = ['GL_NONE'] + ['GL_COLOR_ATTACHMENT%d' % i for i in range(8)] + [
    'GL_BACK', 'GL_FRONT_LEFT', 'GL_BACK_LEFT', 'GL_FRONT', 'GL_COLOR_ATTACHMENT8']
DRAW_BUFFERS_GEN = 'int:0:3|int:-1:9 enums:9:draw_buffers_entry'
FB_NAME_GEN = 'any_name:framebuffer|uint:0:0'
cmd('glDrawBuffer', 'GLenum buf', 'enum:color_buffer', 'draw_buffer(v.draw_framebuffer_binding[0], buf);')
cmd('glDrawBuffers', 'GLsizei n, const GLenum * bufs', DRAW_BUFFERS_GEN,
    'draw_buffers(v.draw_framebuffer_binding[0], n, bufs);')
cmd('glReadBuffer', 'GLenum src', 'enum:color_buffer', 'read_buffer(v.read_framebuffer_binding[0], src);')
cmd('glNamedFramebufferDrawBuffer', 'GLuint framebuffer, GLenum buf', FB_NAME_GEN + ' enum:color_buffer', '''
  if (named_framebuffer_for_buffers(framebuffer)) draw_buffer(framebuffer, buf);''')
cmd('glNamedFramebufferDrawBuffers', 'GLuint framebuffer, GLsizei n, const GLenum * bufs',
    FB_NAME_GEN + ' ' + DRAW_BUFFERS_GEN, '''
  if (named_framebuffer_for_buffers(framebuffer)) draw_buffers(framebuffer, n, bufs);''')
cmd('glNamedFramebufferReadBuffer', 'GLuint framebuffer, GLenum src', FB_NAME_GEN + ' enum:color_buffer', '''
  if (named_framebuffer_for_buffers(framebuffer)) read_buffer(framebuffer, src);''')

# Attachments per framebuffer object (framebuffer_attachments.cpp, as Mesa 22.3's
# fbobject.c); glGet{,Named}FramebufferAttachmentParameteriv answer them. Object state:
# Diff/Switch leave it to the stream. StateFramebuffers.RandomAttachmentSequencesMatchMesa
# mixes them with binds, storage and deletes.
ENUM_LISTS['attachment_point'] = ['GL_' + n for n in '''COLOR_ATTACHMENT0 COLOR_ATTACHMENT1 COLOR_ATTACHMENT2
  COLOR_ATTACHMENT7 COLOR_ATTACHMENT8 COLOR_ATTACHMENT15 COLOR_ATTACHMENT16 DEPTH_ATTACHMENT STENCIL_ATTACHMENT
  DEPTH_STENCIL_ATTACHMENT BACK_LEFT DEPTH'''.split()]
ENUM_LISTS['attachment_textarget'] = ENUM_LISTS['texture_target'] + [
    'GL_TEXTURE_CUBE_MAP_POSITIVE_X', 'GL_TEXTURE_CUBE_MAP_NEGATIVE_Y', 'GL_TEXTURE_CUBE_MAP_NEGATIVE_Z']
ATTACH_LEVEL_GEN = 'int:-1:3|int:10:16'
ATTACH_LAYER_GEN = 'int:-1:7|int:2046:2049'
ATTACH_FB_GEN = 'enum:framebuffer_target enum:attachment_point'
ATTACH_NAMED_GEN = FB_NAME_GEN + ' enum:attachment_point'
cmd('glFramebufferTexture', 'GLenum target, GLenum attachment, GLuint texture, GLint level',
    ATTACH_FB_GEN + ' any_name:texture ' + ATTACH_LEVEL_GEN,
    'framebuffer_texture_target(target, attachment, texture, level, 0, true);')
cmd('glFramebufferTextureLayer', 'GLenum target, GLenum attachment, GLuint texture, GLint level, GLint layer',
    ATTACH_FB_GEN + ' any_name:texture ' + ATTACH_LEVEL_GEN + ' ' + ATTACH_LAYER_GEN,
    'framebuffer_texture_target(target, attachment, texture, level, layer, false);')
for dims in (1, 2):
    cmd('glFramebufferTexture%dD' % dims, 'GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level',
        ATTACH_FB_GEN + ' enum:attachment_textarget any_name:texture ' + ATTACH_LEVEL_GEN,
        'framebuffer_texture_dims(%d, target, attachment, textarget, texture, level, 0);' % dims)
cmd('glFramebufferTexture3D',
    'GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level, GLint zoffset',
    ATTACH_FB_GEN + ' enum:attachment_textarget any_name:texture ' + ATTACH_LEVEL_GEN + ' ' + ATTACH_LAYER_GEN,
    'framebuffer_texture_dims(3, target, attachment, textarget, texture, level, zoffset);')
cmd('glFramebufferRenderbuffer', 'GLenum target, GLenum attachment, GLenum renderbuffertarget, GLuint renderbuffer',
    ATTACH_FB_GEN + ' enum:renderbuffer_target name:renderbuffer',
    'framebuffer_renderbuffer_target(target, attachment, renderbuffertarget, renderbuffer);')
cmd('glNamedFramebufferTexture', 'GLuint framebuffer, GLenum attachment, GLuint texture, GLint level',
    ATTACH_NAMED_GEN + ' any_name:texture ' + ATTACH_LEVEL_GEN,
    'framebuffer_texture_named(framebuffer, attachment, texture, level, 0, true);')
cmd('glNamedFramebufferTextureLayer', 'GLuint framebuffer, GLenum attachment, GLuint texture, GLint level, GLint layer',
    ATTACH_NAMED_GEN + ' any_name:texture ' + ATTACH_LEVEL_GEN + ' ' + ATTACH_LAYER_GEN,
    'framebuffer_texture_named(framebuffer, attachment, texture, level, layer, false);')
cmd('glNamedFramebufferRenderbuffer',
    'GLuint framebuffer, GLenum attachment, GLenum renderbuffertarget, GLuint renderbuffer',
    ATTACH_NAMED_GEN + ' enum:renderbuffer_target name:renderbuffer',
    'framebuffer_renderbuffer_named(framebuffer, attachment, renderbuffertarget, renderbuffer);')

# --- Vertex array objects (vertex_arrays.cpp, as Mesa 22.3's arrayobj.c/varray.c) ------
# Per VAO (the default one too): the generic attribute arrays (enable, format, stride,
# pointer, binding index, relative offset) and the vertex buffer bindings (buffer,
# offset, stride, divisor), the element array buffer; answered by glGetVertexAttrib*v,
# glGetVertexAttribPointerv, glGet*i_v(GL_VERTEX_BINDING_*), glGetVertexArray*iv and
# glIsVertexArray. Object state: Diff/Switch leave it to the stream. The multi-binds
# (glBindVertexBuffers, glVertexArrayVertexBuffers) and glVertexArrayElementBuffer,
# whose errors depend on which buffer names are objects: vertex_array_multi_binds.cpp.
ENUM_LISTS['vertex_attrib_type'] = ['GL_' + n for n in '''BYTE UNSIGNED_BYTE SHORT UNSIGNED_SHORT INT UNSIGNED_INT
  HALF_FLOAT FLOAT DOUBLE FIXED INT_2_10_10_10_REV UNSIGNED_INT_2_10_10_10_REV UNSIGNED_INT_10F_11F_11F_REV
  HALF_FLOAT_OES UNSIGNED_INT64_ARB BOOL'''.split()]
VA_SIZE_GEN = 'int:0:5|int:32993:32993'  # 1-4, refused sizes, GL_BGRA
VA_STRIDE_GEN = 'int:-2:40|int:2040:2050'
VA_POINTER_GEN = 'offset:0:0|offset:1:64'
VA_RELATIVE_GEN = 'uint:0:64|uint:2040:2050'
# New names (the tests' pools are fixed): StateVertexArrays.* tests them.
cmd('glGenVertexArrays', 'GLsizei n, GLuint * arrays', 'none', 'gen_vertex_arrays(n, arrays, false);', child_first=True)
cmd('glCreateVertexArrays', 'GLsizei n, GLuint * arrays', 'none', 'gen_vertex_arrays(n, arrays, true);',
    child_first=True)
cmd('glDeleteVertexArrays', 'GLsizei n, const GLuint * arrays', 'int:-1:2 names:vertex_array',
    'delete_vertex_arrays(n, arrays);')
for name, on in (('Enable', 'true'), ('Disable', 'false')):
    cmd('gl%sVertexAttribArray' % name, 'GLuint index', 'uint:0:17',
        'vertex_attrib_enable(&bound_vertex_array(), index, %s);' % on)
    cmd('gl%sVertexArrayAttrib' % name, 'GLuint vaobj, GLuint index', 'any_name:vertex_array uint:0:17',
        'vertex_attrib_enable(vertex_array_for_dsa(vaobj), index, %s);' % on)
cmd('glVertexAttribPointer', 'GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride, '
    'const void * pointer', 'uint:0:17 %s enum:vertex_attrib_type bool %s %s' % (VA_SIZE_GEN, VA_STRIDE_GEN, VA_POINTER_GEN),
    'vertex_attrib_pointer(index, VertexAttribKind::floats, size, type, normalized, stride, pointer);')
for suffix, kind in (('I', 'integer'), ('L', 'doubles')):
    cmd('glVertexAttrib%sPointer' % suffix, 'GLuint index, GLint size, GLenum type, GLsizei stride, const void * pointer',
        'uint:0:17 %s enum:vertex_attrib_type %s %s' % (VA_SIZE_GEN, VA_STRIDE_GEN, VA_POINTER_GEN),
        'vertex_attrib_pointer(index, VertexAttribKind::%s, size, type, GL_FALSE, stride, pointer);' % kind)
for suffix, kind in (('', 'floats'), ('I', 'integer'), ('L', 'doubles')):
    normalized = (', GLboolean normalized', ' bool', 'normalized') if not suffix else ('', '', 'GL_FALSE')
    cmd('glVertexAttrib%sFormat' % suffix,
        'GLuint attribindex, GLint size, GLenum type%s, GLuint relativeoffset' % normalized[0],
        'uint:0:17 %s enum:vertex_attrib_type%s %s' % (VA_SIZE_GEN, normalized[1], VA_RELATIVE_GEN),
        'vertex_attrib_format(&bound_vertex_array(), attribindex, VertexAttribKind::%s, size, type, %s, relativeoffset);'
        % (kind, normalized[2]))
    cmd('glVertexArrayAttrib%sFormat' % suffix,
        'GLuint vaobj, GLuint attribindex, GLint size, GLenum type%s, GLuint relativeoffset' % normalized[0],
        'any_name:vertex_array uint:0:17 %s enum:vertex_attrib_type%s %s' % (VA_SIZE_GEN, normalized[1], VA_RELATIVE_GEN),
        'vertex_attrib_format(vertex_array_for_dsa(vaobj), attribindex, VertexAttribKind::%s, size, type, %s, '
        'relativeoffset);' % (kind, normalized[2]))
cmd('glVertexAttribBinding', 'GLuint attribindex, GLuint bindingindex', 'uint:0:17 uint:0:17',
    'vertex_attrib_binding(&bound_vertex_array(), attribindex, bindingindex);')
cmd('glVertexArrayAttribBinding', 'GLuint vaobj, GLuint attribindex, GLuint bindingindex',
    'any_name:vertex_array uint:0:17 uint:0:17', 'vertex_attrib_binding(vertex_array_for_dsa(vaobj), attribindex, bindingindex);')
cmd('glVertexBindingDivisor', 'GLuint bindingindex, GLuint divisor', 'uint:0:17 uint:0:3',
    'vertex_binding_divisor(&bound_vertex_array(), bindingindex, divisor);')
cmd('glVertexArrayBindingDivisor', 'GLuint vaobj, GLuint bindingindex, GLuint divisor',
    'any_name:vertex_array uint:0:17 uint:0:3', 'vertex_binding_divisor(vertex_array_for_dsa(vaobj), bindingindex, divisor);')
cmd('glVertexAttribDivisor', 'GLuint index, GLuint divisor', 'uint:0:17 uint:0:3', 'vertex_attrib_divisor(index, divisor);')
cmd('glBindVertexBuffer', 'GLuint bindingindex, GLuint buffer, GLintptr offset, GLsizei stride',
    'uint:0:17 name:buffer int:-4:4096 ' + VA_STRIDE_GEN,
    'bind_vertex_buffer(&bound_vertex_array(), bindingindex, buffer, offset, stride);')
cmd('glVertexArrayVertexBuffer', 'GLuint vaobj, GLuint bindingindex, GLuint buffer, GLintptr offset, GLsizei stride',
    'any_name:vertex_array uint:0:17 name:buffer int:-4:4096 ' + VA_STRIDE_GEN,
    'bind_vertex_buffer(vertex_array_for_dsa(vaobj), bindingindex, buffer, offset, stride);')
MULTI_BIND_PARAMS = 'GLuint first, GLsizei count, const GLuint * buffers, const GLintptr * offsets, const GLsizei * strides'
MULTI_BIND_GEN = 'uint:0:17 int:-1:4 names:buffer intptrv:4:-2:4096 iv:4:-2:2050'
cmd('glBindVertexBuffers', MULTI_BIND_PARAMS, MULTI_BIND_GEN,
    'bind_vertex_buffers(&bound_vertex_array(), first, count, buffers, offsets, strides);')
cmd('glVertexArrayVertexBuffers', 'GLuint vaobj, ' + MULTI_BIND_PARAMS, 'any_name:vertex_array ' + MULTI_BIND_GEN,
    'bind_vertex_buffers(vertex_array_for_dsa(vaobj), first, count, buffers, offsets, strides);')
cmd('glVertexArrayElementBuffer', 'GLuint vaobj, GLuint buffer', 'any_name:vertex_array name:buffer',
    'vertex_array_element_buffer(vaobj, buffer);')
# The legacy client arrays' formats, strides, pointers and buffers (legacy_arrays.cpp):
# the bound VAO's arrays, as Mesa's _mesa_*Pointer validate and store them; the texture
# coordinates of the client active texture. EXT_vertex_array's forms take a count Mesa
# ignores.
LEGACY_POINTERS = [  # (command, cap, takes a size, takes a type)
    ('glVertexPointer', 'GL_VERTEX_ARRAY', True, True), ('glNormalPointer', 'GL_NORMAL_ARRAY', False, True),
    ('glColorPointer', 'GL_COLOR_ARRAY', True, True), ('glSecondaryColorPointer', 'GL_SECONDARY_COLOR_ARRAY', True, True),
    ('glFogCoordPointer', 'GL_FOG_COORD_ARRAY', False, True), ('glIndexPointer', 'GL_INDEX_ARRAY', False, True),
    ('glEdgeFlagPointer', 'GL_EDGE_FLAG_ARRAY', False, False), ('glTexCoordPointer', 'GL_TEXTURE_COORD_ARRAY', True, True),
]
for name, cap, sized, typed in LEGACY_POINTERS:
    params = (['GLint size'] if sized else []) + (['GLenum type'] if typed else []) + ['GLsizei stride']
    gen = ([VA_SIZE_GEN] if sized else []) + (['enum:vertex_attrib_type'] if typed else []) + [VA_STRIDE_GEN]
    body = 'legacy_array_pointer(%s, %s, %s, stride, pointer);' % (cap, 'size' if sized else '0',
                                                                    'type' if typed else '0')
    cmd(name, ', '.join(params + ['const void * pointer']), ' '.join(gen + [VA_POINTER_GEN]), body)
    if name not in ('glSecondaryColorPointer', 'glFogCoordPointer'):  # (EXT_vertex_array has none)
        # (glEdgeFlagPointerEXT's pointer is a GLboolean*, which the random offsets are not:
        # left out of the random tests, its body is glEdgeFlagPointer's.)
        edge = name == 'glEdgeFlagPointer'
        cmd(name + 'EXT', ', '.join(params + ['GLsizei count', 'const GLboolean * pointer' if edge else 'const void * pointer']),
            'none' if edge else ' '.join(gen + ['int:0:4', VA_POINTER_GEN]), body)

# --- Materials (glMaterial*, answered by glGetMaterial{f,i}v) and GL_COLOR_MATERIAL --------
# While GL_COLOR_MATERIAL is on, the attributes glColorMaterial selects follow the
# current color (Mesa: on glEnable, on glColorMaterial and on every glColor; glMaterial
# leaves them alone), Context::color_material_follow(). The calls with that side effect
# (glColor, glColorMaterial, glMaterial) are emitted with it off in the destination; each
# invalidates the enable, restored after them all (its group is the last), which copies
# the current color again into exactly the attributes the target context has following it.
MATERIAL_FIELDS = [  # (name, pname, count, default, normalized in glGetMaterialiv)
    ('ambient', 'GL_AMBIENT', 4, [0.2, 0.2, 0.2, 1], True),
    ('diffuse', 'GL_DIFFUSE', 4, [0.8, 0.8, 0.8, 1], True),
    ('specular', 'GL_SPECULAR', 4, [0, 0, 0, 1], True),
    ('emission', 'GL_EMISSION', 4, [0, 0, 0, 1], True),
    ('shininess', 'GL_SHININESS', 1, 0, False),
    ('color_indexes', 'GL_COLOR_INDEXES', 3, [0, 1, 1], False),
]
for name, pname, count, default, norm in MATERIAL_FIELDS:
    fid = 'material_' + name
    item(fid, 'material', [F(pname, 'float', count, default, norm=norm, id=fid, plain=False, query='material')],
         'code:(void)cursor; d->glDisable(GL_COLOR_MATERIAL); '
         'd->glMaterialfv(unit ? GL_BACK : GL_FRONT, %s, v.%s[unit]);' % (pname, fid),
         units='material_face', invalidates='enable_color_material')
item('enable_color_material', 'color_material_enable', [F('GL_COLOR_MATERIAL', 'bool')], 'enable:GL_COLOR_MATERIAL')
ENUM_LISTS['material_parameter'] = [p for _, p, _, _, _ in MATERIAL_FIELDS] + ['GL_AMBIENT_AND_DIFFUSE']
ENUM_LISTS['material_scalar'] = ['GL_SHININESS']
# Context::material validates and stores (materials.cpp). glMaterialiv maps colors from
# the integer range (INT_TO_FLOAT) and converts the rest, as Mesa does.
# Mesa 22 quirk, not mirrored: glMaterial's values and the color glColor gives the
# material reach it at Mesa's next flush of current values (a draw, a query), with the
# GL_COLOR_MATERIAL settings of that time: a glEnable(GL_COLOR_MATERIAL) right after
# glMaterial leaves glMaterial's values over the color, a glColorMaterial right after
# glColor gives the color only to the attributes of the new mode. The tracker cannot see
# Mesa's flushes (draws are not setters) and applies both at once, as the spec says;
# the random tests (`flush_after`) query Mesa's material after each glMaterial and
# glColor. Diff/Switch are unaffected (they emit the target's values with
# GL_COLOR_MATERIAL off, and enable it last, which copies the color again).
cmd('glMaterialfv', 'GLenum face, GLenum pname, const GLfloat * params', 'flush_after enum:face enum:material_parameter fv:4:-2:2',
    'material(face, pname, params);')
cmd('glMaterialiv', 'GLenum face, GLenum pname, const GLint * params', 'flush_after enum:face enum:material_parameter iv:4:-3:130', '''
  GLfloat p[4] = {};
  if (pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR || pname == GL_EMISSION ||
      pname == GL_AMBIENT_AND_DIFFUSE)
    for (int i = 0; i < 4; ++i) p[i] = int_to_float_norm(params[i]);
  else if (pname == GL_SHININESS) p[0] = GLfloat(params[0]);
  else if (pname == GL_COLOR_INDEXES) for (int i = 0; i < 3; ++i) p[i] = GLfloat(params[i]);
  material(face, pname, p);''')
# Mesa 22's glMaterialf/glMateriali pass {param, ?, ?, ?} (uninitialized) to glMaterialfv:
# the random tests give them only GL_SHININESS (`only:`, never another enum).
cmd('glMaterialf', 'GLenum face, GLenum pname, GLfloat param', 'flush_after enum:face only:material_scalar float:-1:130', '''
  const GLfloat p[4] = {param, 0, 0, 0};
  material(face, pname, p);''')
cmd('glMateriali', 'GLenum face, GLenum pname, GLint param', 'flush_after enum:face only:material_scalar int:-1:130', '''
  const GLfloat p[4] = {GLfloat(param), 0, 0, 0};
  material(face, pname, p);''')

# --- Texture environment (glTexEnv*, answered by glGetTexEnv{f,i}v) ----------------------
# GL_TEXTURE_ENV state exists for the fixed-function units (GL_MAX_TEXTURE_COORDS): Mesa
# ignores glTexEnv(GL_TEXTURE_ENV) on the others and answers nothing there. The LOD bias
# (GL_TEXTURE_FILTER_CONTROL) exists for every image unit; GL_COORD_REPLACE
# (GL_POINT_SPRITE) for the coordinate units (others: GL_INVALID_OPERATION). Validation in
# Context::tex_env (texture_env.cpp), as Mesa's texenv.c, with llvmpipe's extensions
# (ARB_texture_env_crossbar, EXT_texture_env_dot3, ATI_texture_env_combine3,
# NV_texture_env_combine4).
TEX_ENV_FIELDS = [  # (id, pname, type, count, default)
    ('tex_env_mode', 'GL_TEXTURE_ENV_MODE', 'enum', 1, 'GL_MODULATE'),
    ('tex_env_color', 'GL_TEXTURE_ENV_COLOR', 'float', 4, 0),
    ('combine_rgb', 'GL_COMBINE_RGB', 'enum', 1, 'GL_MODULATE'),
    ('combine_alpha', 'GL_COMBINE_ALPHA', 'enum', 1, 'GL_MODULATE'),
] + [('src%d_%s' % (i, c), 'GL_SOURCE%d_%s%s' % (i, c.upper(), '_NV' if i == 3 else ''), 'enum', 1, d)
     for c in ('rgb', 'alpha') for i, d in enumerate(['GL_TEXTURE', 'GL_PREVIOUS', 'GL_CONSTANT', 'GL_CONSTANT'])] + [
    ('operand%d_%s' % (i, c), 'GL_OPERAND%d_%s%s' % (i, c.upper(), '_NV' if i == 3 else ''), 'enum', 1, d)
    for c, ds in (('rgb', ['GL_SRC_COLOR', 'GL_SRC_COLOR', 'GL_SRC_ALPHA', 'GL_SRC_ALPHA']),
                  ('alpha', ['GL_SRC_ALPHA'] * 4)) for i, d in enumerate(ds)] + [
    ('tex_env_rgb_scale', 'GL_RGB_SCALE', 'float', 1, 1),
    ('tex_env_alpha_scale', 'GL_ALPHA_SCALE', 'float', 1, 1),
]
for fid, pname, t, count, default in TEX_ENV_FIELDS:
    if fid == 'tex_env_color':
        emit = 'glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, &tex_env_color)'
    elif t == 'float':
        emit = 'glTexEnvf(GL_TEXTURE_ENV, %s, *)' % pname
    else:
        emit = 'glTexEnvi(GL_TEXTURE_ENV, %s, GLint(*))' % pname
    item(fid, 'texture_env', [F(pname, t, count, default, norm=t == 'float', clamp=fid == 'tex_env_color', id=fid,
                                plain=False, query='tex_env')], emit, units='texture_coord')
item('coord_replace', 'texture_env', [F('GL_COORD_REPLACE', 'bool', id='coord_replace', plain=False, query='tex_env')],
     'glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, *)', units='texture_coord')
item('texture_lod_bias', 'texture_filter_control', [F('GL_TEXTURE_LOD_BIAS', 'float', id='texture_lod_bias',
                                                      plain=False, query='tex_env')],
     'glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, *)', units='texture')
ENUM_LISTS['tex_env_target'] = ['GL_TEXTURE_ENV', 'GL_TEXTURE_FILTER_CONTROL', 'GL_POINT_SPRITE']
ENUM_LISTS['tex_env_pname'] = [p for _, p, _, _, _ in TEX_ENV_FIELDS] + ['GL_COORD_REPLACE', 'GL_TEXTURE_LOD_BIAS']
# Values the pnames take (GL_ZERO and GL_ONE double as GL_FALSE and GL_TRUE).
ENUM_LISTS['tex_env_value'] = ['GL_' + n for n in '''MODULATE BLEND DECAL REPLACE ADD COMBINE REPLACE_EXT COMBINE4_NV
  ADD_SIGNED INTERPOLATE SUBTRACT DOT3_RGB DOT3_RGBA DOT3_RGB_EXT DOT3_RGBA_EXT MODULATE_ADD_ATI
  MODULATE_SIGNED_ADD_ATI MODULATE_SUBTRACT_ATI TEXTURE CONSTANT PRIMARY_COLOR PREVIOUS TEXTURE0 TEXTURE1 TEXTURE7
  ZERO ONE SRC_COLOR ONE_MINUS_SRC_COLOR SRC_ALPHA ONE_MINUS_SRC_ALPHA'''.split()]
# Mesa's glTexEnvf/glTexEnvi pass {param, 0, 0, 0} to glTexEnvfv; glTexEnviv maps the
# color from the integer range (INT_TO_FLOAT).
cmd('glTexEnvf', 'GLenum target, GLenum pname, GLfloat param',
    'enum:tex_env_target enum:tex_env_pname enum:tex_env_value|float:-2:5|float:1:1|float:2:2|float:4:4', '''
  const GLfloat p[4] = {param, 0, 0, 0};
  tex_env(target, pname, p);''')
cmd('glTexEnvi', 'GLenum target, GLenum pname, GLint param',
    'enum:tex_env_target enum:tex_env_pname enum:tex_env_value|int:-1:5', '''
  const GLfloat p[4] = {GLfloat(param), 0, 0, 0};
  tex_env(target, pname, p);''')
cmd('glTexEnvfv', 'GLenum target, GLenum pname, const GLfloat * params',
    'enum:tex_env_target enum:tex_env_pname fv:4:-1.5:1.5', 'tex_env(target, pname, params);')
cmd('glTexEnviv', 'GLenum target, GLenum pname, const GLint * params',
    'enum:tex_env_target enum:tex_env_pname iv:4:-3:5', '''
  GLfloat p[4] = {GLfloat(params[0]), 0, 0, 0};
  if (pname == GL_TEXTURE_ENV_COLOR) for (int i = 0; i < 4; ++i) p[i] = int_to_float_norm(params[i]);
  tex_env(target, pname, p);''')

# --- Generic vertex attributes: current values (glVertexAttrib*, glGetVertexAttrib*v) ----
# Answered by glGetVertexAttrib{f,i,d}v(index, GL_CURRENT_VERTEX_ATTRIB)
# (Context::get_vertex_attribfv, vertex_attribs.cpp). In the compatibility profile
# attribute 0 is the vertex position: glVertexAttrib*(0, ...) is glVertex (no state) and
# its current value is GL_INVALID_OPERATION; the emitter skips it.
item('current_vertex_attrib', 'vertex_attrib', [F('GL_CURRENT_VERTEX_ATTRIB', 'float', 4, [0, 0, 0, 1],
                                                  id='current_vertex_attrib', plain=False, query='vertex_attrib')],
     'code:(void)cursor; if (unit != 0) d->glVertexAttrib4fv(unit, v.current_vertex_attrib[unit]);',
     units='vertex_attrib', bitwise=True)
VERTEX_ATTRIB_CHECK = '''
  if (index >= GLuint(limits_.max_vertex_attribs)) return error(GL_INVALID_VALUE);
  if (index == 0) return;  // glVertex: a vertex, no current value
  '''
cmd('glVertexAttrib1f', 'GLuint index, GLfloat x', 'uint:1:17 float:-2:2',
    VERTEX_ATTRIB_CHECK + 'set_current_vertex_attrib(index, x, 0, 0, 1);')
cmd('glVertexAttrib2f', 'GLuint index, GLfloat x, GLfloat y', 'uint:1:17 float:-2:2 float:-2:2',
    VERTEX_ATTRIB_CHECK + 'set_current_vertex_attrib(index, x, y, 0, 1);')
cmd('glVertexAttrib3f', 'GLuint index, GLfloat x, GLfloat y, GLfloat z', 'uint:1:17 float:-2:2 float:-2:2 float:-2:2',
    VERTEX_ATTRIB_CHECK + 'set_current_vertex_attrib(index, x, y, z, 1);')
cmd('glVertexAttrib4f', 'GLuint index, GLfloat x, GLfloat y, GLfloat z, GLfloat w',
    'uint:1:17 float:-2:2 float:-2:2 float:-2:2 float:-2:2',
    VERTEX_ATTRIB_CHECK + 'set_current_vertex_attrib(index, x, y, z, w);')
cmd('glVertexAttrib4fv', 'GLuint index, const GLfloat * v_', 'uint:1:17 fv:4:-2:2',
    VERTEX_ATTRIB_CHECK + 'set_current_vertex_attrib(index, v_[0], v_[1], v_[2], v_[3]);')
cmd('glVertexAttrib4d', 'GLuint index, GLdouble x, GLdouble y, GLdouble z, GLdouble w',
    'uint:1:17 double:-2:2 double:-2:2 double:-2:2 double:-2:2',
    VERTEX_ATTRIB_CHECK + 'set_current_vertex_attrib(index, GLfloat(x), GLfloat(y), GLfloat(z), GLfloat(w));')

# Every other form of the current-attribute setters above (current_attrib_variants.py).
import current_attrib_variants  # noqa: E402
current_attrib_variants.add_current_attrib_variants(cmd, {c.name for c in commands})

# Enables last: they refer to every enable item above.
ENABLE_SWITCH = '\n'.join(['    case %s: set_enable_%s(VALUE);%s return;' %
                           (c, c[3:].lower(), ' color_material_follow();' if c == 'GL_COLOR_MATERIAL' else '')
                           for c in ENABLE_CAPS] +
                          ['    case %s: set_enable_%s(VALUE); return;' % a for a in ENABLE_ALIAS_CASES] +
                          ['    case %s: if (active_unit() >= unsigned(limits_.max_texture_units)) '
                           'return%s; set_enable_%s(active_unit(), VALUE); return;'
                           % (c, ' error(GL_INVALID_OPERATION)' if 'GEN' in c else '', c[3:].lower())
                           for c in ENUM_LISTS['texture_enable_cap']] +
                          ['    case %s: return client_state(cap, VALUE);' % c for c in ENUM_LISTS['untracked_cap']] +
                          ['    case %s: for (unsigned i = 0; i < unsigned(limits_.%s); ++i) set_enable_%s(i, VALUE); '
                           'return;' % (c, limit, name) for c, name, limit in INDEXED_ENABLES] +
                          # Mesa takes the sample coverage invert flag as a cap too.
                          ['    case GL_SAMPLE_COVERAGE_INVERT: set_sample_coverage(v.sample_coverage_value[0], VALUE); return;'])
cmd('glEnable', 'GLenum cap', 'enum:enable_cap', '''
  switch (cap) {
%s
    default: return error(GL_INVALID_ENUM);
  }''' % ENABLE_SWITCH.replace('VALUE', 'true'))
cmd('glDisable', 'GLenum cap', 'enum:enable_cap', '''
  switch (cap) {
%s
    default: return error(GL_INVALID_ENUM);
  }''' % ENABLE_SWITCH.replace('VALUE', 'false'))

# glEnablei/glDisablei: the per-index caps (Mesa checks the cap before the index).
INDEXED_ENABLE_SWITCH = '\n'.join(
    '    case %s:\n      if (index >= GLuint(limits_.%s)) return error(GL_INVALID_VALUE);\n'
    '      set_enable_%s(index, ON);\n      return;' % (c, limit, name) for c, name, limit in INDEXED_ENABLES)
# Mesa also takes the texture unit caps, the index naming the unit (as glActiveTexture,
# glEnable, then the old unit again).
TEXTURE_UNIT_ENABLEI_SWITCH = '\n'.join(
    '    case %s:\n      if (index >= GLuint(limits_.max_combined_texture_image_units)) return error(GL_INVALID_VALUE);\n'
    '      if (index >= GLuint(limits_.max_texture_units)) return%s;\n'
    '      set_enable_%s(index, STATE);\n      return;' % (c, ' error(GL_INVALID_OPERATION)' if 'GEN' in c else '',
                                                         c[3:].lower())
    for c in ENUM_LISTS['texture_enable_cap'])
ENUM_LISTS['indexed_enable_cap'] = ENUM_LISTS['indexed_cap'] + ENUM_LISTS['texture_enable_cap']
for name, value in (('glEnablei', 'true'), ('glDisablei', 'false')):
    cmd(name, 'GLenum target, GLuint index', 'enum:indexed_enable_cap uint:0:17', '''
  switch (target) {
%s
%s
    default: return error(GL_INVALID_ENUM);
  }''' % (INDEXED_ENABLE_SWITCH.replace('ON', value), TEXTURE_UNIT_ENABLEI_SWITCH.replace('STATE', value)))
