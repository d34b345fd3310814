/* The API model as data: one record per command (GL, glstream's own, GLX) and per enum.
 * Filled by the generated gl_api_info.c; read by the print SPU, the libffi
 * interception layer, GetProcAddress and the tests. */
#ifndef GLSTREAM_GL_API_INFO_H
#define GLSTREAM_GL_API_INFO_H
#include <stddef.h>
#include <stdint.h>

#include "glstream/gl_api.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How a value is passed and printed. ENUM/BITFIELD are 32-bit unsigned. */
typedef enum GlsValueKind {
  GLS_KIND_VOID,
  GLS_KIND_BOOLEAN,
  GLS_KIND_INT8,
  GLS_KIND_UINT8,
  GLS_KIND_INT16,
  GLS_KIND_UINT16,
  GLS_KIND_INT32,
  GLS_KIND_UINT32,
  GLS_KIND_ENUM,
  GLS_KIND_BITFIELD,
  GLS_KIND_INT64,
  GLS_KIND_UINT64,
  GLS_KIND_FLOAT,
  GLS_KIND_DOUBLE,
  GLS_KIND_POINTER
} GlsValueKind;

enum {
  GLS_PARAM_POINTER = 1u << 0,
  GLS_PARAM_CONST = 1u << 1,
  GLS_PARAM_STRING = 1u << 2 /* const char*, NUL-terminated unless a length says otherwise */
};

typedef enum GlsOrigin {
  GLS_ORIGIN_CORE,      /* in a GL 1.0-4.6 feature (core or compatibility profile) */
  GLS_ORIGIN_EXTENSION, /* only in GL extensions */
  GLS_ORIGIN_GLSTREAM,  /* glstream's own: parallel API and window/context management */
  GLS_ORIGIN_GLX        /* GLX, from glx.xml (not a dispatch slot) */
} GlsOrigin;

typedef struct GlsParamInfo {
  const char* name;
  const char* c_type;    /* as declared, e.g. "const GLfloat *" */
  GlsValueKind kind;     /* how the argument itself is passed */
  GlsValueKind pointee;  /* for a single-level pointer, what it points at */
  uint32_t flags;        /* GLS_PARAM_* */
  const char* group;     /* gl.xml enum group, "" if none */
  const char* length;    /* gl.xml len attribute, "" if none */
} GlsParamInfo;

typedef struct GlsFunctionInfo {
  const char* name;
  const char* return_type;
  GlsValueKind return_kind;
  const char* return_group;
  uint32_t first_param; /* index into gls_param_table */
  uint32_t param_count;
  GlsOrigin origin;
} GlsFunctionInfo;

typedef struct GlsEnumInfo {
  uint64_t value;
  const char* name;
  const char* groups; /* comma-separated gl.xml groups */
  int bitmask;        /* declared in a bitmask <enums> block */
} GlsEnumInfo;

/* GLS_FUNCTION_COUNT entries, indexed by GlsFunctionId. */
extern const GlsFunctionInfo* const gls_function_table;
/* GLS_GLX_FUNCTION_COUNT entries. */
extern const GlsFunctionInfo* const gls_glx_function_table;
extern const GlsParamInfo* const gls_param_table;
/* Sorted by value; for one value the preferred (core, unsuffixed) name comes first. */
extern const GlsEnumInfo* const gls_enum_table;
extern const size_t gls_enum_count;
extern const char gls_api_hash_text[];

/* Lookups over the tables above (glapi/lookup.cpp). */
/* The slot of a command by name, or -1. */
int gls_function_lookup(const char* name);
/* The GLX command by name (index into gls_glx_function_table), or -1. */
int gls_glx_function_lookup(const char* name);
/* The best name for an enum value: one in `group` if given and any matches, else the
 * preferred name; NULL if the value has no name. */
const char* gls_enum_name(uint64_t value, const char* group);
/* The value of an enum by name; returns 0 and sets *found = 0 if unknown. */
uint64_t gls_enum_value(const char* name, int* found);

#ifdef __cplusplus
}
#endif
#endif
