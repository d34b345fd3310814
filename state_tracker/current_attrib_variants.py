# The other gl.xml forms of the current-attribute setters (read by state_items.py):
# glColor3ub, glNormal3s, glTexCoord2iv, glVertexAttrib4Nubv... Each converts its
# arguments to floats as Mesa 22.3 does (main/macros.h, vbo_attrib_tmp.h) and sets the
# same state as the float form state_items.py defines. Without them the send SPU lost
# local answers at the first glColor3ub of a legacy application.
#
# Conversions: "normalized" families (colors, normals, glVertexAttrib4N*) map integers
# with Mesa's BYTE_TO_FLOAT etc. (Context::normalized_to_float); the others cast.
# StateCurrentAttribVariants.* (tests/state/current_attrib_variants_test.cpp) calls every
# form with edge and random values against OSMesa, bit for bit.
#
# The integer (glVertexAttribI*) and double (glVertexAttribL*) generic forms keep their
# values unconverted in GL and are not tracked (the send SPU forwards their queries).

C_TYPES = {'b': 'GLbyte', 'ub': 'GLubyte', 's': 'GLshort', 'us': 'GLushort', 'i': 'GLint', 'ui': 'GLuint',
           'f': 'GLfloat', 'd': 'GLdouble'}
COMPONENT_NAMES = ['x_', 'y_', 'z_', 'w_']


def _value(suffix, expr, normalized):
    if suffix == 'f':
        return expr
    if suffix == 'd' or not normalized:
        return 'GLfloat(%s)' % expr
    return 'normalized_to_float(%s)' % expr


def _forms(size, suffixes, vector=True, scalar=True):
    for suffix in suffixes:
        if scalar:
            yield size, suffix, False
        if vector:
            yield size, suffix, True


def _define(cmd, defined, name, lead_params, size, suffix, vector, normalized, body_of):
    if name in defined:
        return
    c_type = C_TYPES[suffix]
    if vector:
        params = lead_params + ['const %s * p_' % c_type]
        values = [_value(suffix, 'p_[%d]' % k, normalized) for k in range(size)]
    else:
        params = lead_params + ['%s %s' % (c_type, COMPONENT_NAMES[k]) for k in range(size)]
        values = [_value(suffix, COMPONENT_NAMES[k], normalized) for k in range(size)]
    cmd(name, ', '.join(params), 'none', body_of(values))
    defined.add(name)


def _filled(values, defaults):
    """The components a shorter form leaves out take the spec's defaults (0, 0, 0, 1)."""
    return values + defaults[len(values):]


def add_current_attrib_variants(cmd, defined):
    """Defines (through state_items.cmd) every form not in `defined` (names already defined)."""
    ints = ['b', 's', 'i', 'ub', 'us', 'ui']
    all_types = ints + ['f', 'd']
    for size in (3, 4):
        for _, suffix, vector in _forms(size, all_types):
            _define(cmd, defined, 'glColor%d%s%s' % (size, suffix, 'v' if vector else ''), [], size, suffix, vector,
                    True, lambda v: 'set_current_color(%s); color_material_follow();'
                    % ', '.join(_filled(v, ['0', '0', '0', '1.0f'])))
    for _, suffix, vector in _forms(3, all_types):
        _define(cmd, defined, 'glSecondaryColor3%s%s' % (suffix, 'v' if vector else ''), [], 3, suffix, vector, True,
                lambda v: 'set_current_secondary_color(%s, 1.0f);' % ', '.join(v))
    for _, suffix, vector in _forms(3, ['b', 's', 'i', 'f', 'd']):
        _define(cmd, defined, 'glNormal3%s%s' % (suffix, 'v' if vector else ''), [], 3, suffix, vector, True,
                lambda v: 'set_current_normal(%s);' % ', '.join(v))
    for size in (1, 2, 3, 4):
        for _, suffix, vector in _forms(size, ['s', 'i', 'f', 'd']):
            coords = lambda v: ', '.join(_filled(v, ['0', '0', '0', '1']))  # noqa: E731
            _define(cmd, defined, 'glTexCoord%d%s%s' % (size, suffix, 'v' if vector else ''), [], size, suffix,
                    vector, False, lambda v: 'set_current_texture_coords(0, %s);' % coords(v))
            # Mesa takes the set from the target's low three bits (see glMultiTexCoord4f).
            _define(cmd, defined, 'glMultiTexCoord%d%s%s' % (size, suffix, 'v' if vector else ''),
                    ['GLenum target'], size, suffix, vector, False,
                    lambda v: 'set_current_texture_coords(target & 7u, %s);' % coords(v))
    for _, suffix, vector in _forms(1, ['s', 'i', 'f', 'd', 'ub']):
        _define(cmd, defined, 'glIndex%s%s' % (suffix, 'v' if vector else ''), [], 1, suffix, vector, False,
                lambda v: 'set_current_index(%s);' % v[0])
    for _, suffix, vector in _forms(1, ['f', 'd']):
        _define(cmd, defined, 'glFogCoord%s%s' % (suffix, 'v' if vector else ''), [], 1, suffix, vector, False,
                lambda v: 'set_current_fog_coord(%s);' % v[0])
    if 'glEdgeFlagv' not in defined:
        cmd('glEdgeFlagv', 'const GLboolean * p_', 'none', 'set_edge_flag(p_[0] == 1);')
        defined.add('glEdgeFlagv')
    add_vertex_attrib_variants(cmd, defined)


VERTEX_ATTRIB_CHECK = '''
  if (index >= GLuint(limits_.max_vertex_attribs)) return error(GL_INVALID_VALUE);
  if (index == 0) return;  // glVertex: a vertex, no current value
  '''


def _vertex_attrib_forms():
    """(name, size, suffix, vector, normalized) of every float-storing glVertexAttrib form."""
    forms = [(size, suffix, vector, False) for size in (1, 2, 3, 4) for _, suffix, vector in _forms(size, ['s', 'f', 'd'])]
    forms += [(4, suffix, True, False) for suffix in ('b', 'i', 'ub', 'us', 'ui')]
    forms += [(4, suffix, True, True) for suffix in ('b', 's', 'i', 'ub', 'us', 'ui')]
    forms += [(4, 'ub', False, True)]
    return [('glVertexAttrib%d%s%s%s' % (size, 'N' if normalized else '', suffix, 'v' if vector else ''),
             size, suffix, vector, normalized) for size, suffix, vector, normalized in forms]


def vertex_attrib_forms():
    """The names (display_lists.py: Mesa checks their index while compiling)."""
    return [form[0] for form in _vertex_attrib_forms()]


def add_vertex_attrib_variants(cmd, defined):
    def body(v):
        return VERTEX_ATTRIB_CHECK + 'set_current_vertex_attrib(index, %s);' % ', '.join(_filled(v, ['0', '0', '0',
                                                                                                      '1']))
    for name, size, suffix, vector, normalized in _vertex_attrib_forms():
        _define(cmd, defined, name, ['GLuint index'], size, suffix, vector, normalized, body)
