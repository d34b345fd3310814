/* The SPU ABI: what a stream processing unit exports and what the host gives it.
 *
 * A SPU is a shared library exporting one C function, glstream_spu_entry(), which
 * returns a static descriptor: the SPU's name, its super SPU, its options as data and a
 * create() hook. The loader builds a chain back to front. For each SPU it
 *   1. builds the super SPU's table for the same child (passthrough: a copy of the child),
 *   2. copies it into the SPU's own table,
 *   3. calls create(), which overwrites the slots the SPU implements.
 * A slot the SPU leaves alone therefore points straight at the super's (usually the
 * child's) function: passing a call through costs no extra indirection.
 *
 * GL functions carry no instance pointer, so a SPU keeps its state in its own globals;
 * the loader refuses a second instance of the same SPU library in one process unless the
 * SPU sets GLS_SPU_MULTI_INSTANCE.
 *
 * Compatibility: the host refuses a SPU whose abi_version or api_hash differs from its
 * own, naming the SPU, its file and both versions. */
#ifndef GLSTREAM_SPU_H
#define GLSTREAM_SPU_H
#include <stddef.h>
#include <stdint.h>

#include "glstream/gl_api.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GLS_SPU_ABI_VERSION 1u
#define GLS_SPU_ENTRY_SYMBOL "glstream_spu_entry"

typedef enum GlsOptionType {
  GLS_OPTION_BOOL,
  GLS_OPTION_INT,
  GLS_OPTION_FLOAT,
  GLS_OPTION_STRING,
  GLS_OPTION_ENUM,        /* one of `choices`, a '|'-separated list */
  GLS_OPTION_INT_VECTOR,  /* `count` ints (0: any number) */
  GLS_OPTION_FLOAT_VECTOR /* `count` floats (0: any number) */
} GlsOptionType;

typedef struct GlsOptionDecl {
  const char* name;
  GlsOptionType type;
  const char* default_value; /* in config syntax: "true", "3", "0.5", "\"text\"", "[1, 2]" */
  const char* help;          /* one line */
  const char* choices;       /* GLS_OPTION_ENUM only */
  uint32_t count;            /* vectors only */
  double min_value, max_value; /* INT/FLOAT (and their vectors) when min_value < max_value */
} GlsOptionDecl;

/* Validated option values, every declared option present (defaults filled in). */
typedef struct GlsOptions GlsOptions;

typedef enum GlsLogLevel { GLS_LOG_DEBUG, GLS_LOG_INFO, GLS_LOG_WARNING, GLS_LOG_ERROR } GlsLogLevel;

/* One intercepted call, as seen by a generic handler (see GlsHost.intercept). */
typedef struct GlsCall {
  GlsFunctionId function;
  void** args;      /* args[i] points at parameter i, typed per gls_function_table */
  void* result;     /* where the return value goes; NULL for void */
} GlsCall;

typedef void (*GlsCallHandler)(void* user_data, const GlsCall* call);

/* Services the host gives a SPU. Stable for the lifetime of the process. */
typedef struct GlsHost {
  uint32_t abi_version;
  void (*log)(GlsLogLevel level, const char* spu_name, const char* message);

  /* Option accessors. The name must be a declared option of the right type; a wrong
   * name or type is a programming error that the host reports and aborts on. */
  int (*option_bool)(const GlsOptions*, const char* name);
  int64_t (*option_int)(const GlsOptions*, const char* name);
  double (*option_float)(const GlsOptions*, const char* name);
  const char* (*option_string)(const GlsOptions*, const char* name); /* also ENUM */
  size_t (*option_ints)(const GlsOptions*, const char* name, int64_t* out, size_t max);
  size_t (*option_floats)(const GlsOptions*, const char* name, double* out, size_t max);

  /* Generic interception: route every slot named in `functions` (NULL-terminated list of
   * command names, or {"*", NULL} for all) through `handler` via a libffi closure built
   * from the API model. `forward_to` receives the original slot values, so the handler
   * may call on with gls_forward(). Returns the number of slots intercepted, or -1 with
   * a logged reason (unknown name). */
  long (*intercept)(GlsDispatch* table, const char* const* functions, GlsCallHandler handler,
                    void* user_data, GlsDispatch* forward_to);
  /* Calls table's slot for call->function with call's arguments and result. */
  void (*forward)(const GlsDispatch* table, const GlsCall* call);

  /* Where the host's data lives (e.g. <prefix>/share/glstream), for SPUs that ship files. */
  const char* data_dir;
} GlsHost;

typedef struct GlsSpuCreateArgs {
  const GlsHost* host;
  const GlsOptions* options;
  const GlsDispatch* child; /* finished table of the next SPU; NULL for the last SPU */
  const GlsDispatch* super; /* finished table of the super SPU; NULL when it has none */
  GlsDispatch* self;        /* pre-filled from super (or zeroed); overwrite what you implement */
  const char* node_name;    /* the config node this chain belongs to */
  int in_app_process;       /* 1 in the application's process, 0 in a server */
} GlsSpuCreateArgs;

typedef struct GlsSpuDescriptor {
  uint32_t abi_version; /* GLS_SPU_ABI_VERSION */
  uint64_t api_hash;    /* GLS_API_HASH */
  const char* name;
  const char* super_name; /* usually "passthrough"; NULL for none */
  const char* summary;    /* one line for `glstream spu list` */
  const GlsOptionDecl* options;
  size_t option_count;
  /* Returns 0 on success; otherwise writes a reason to error (size error_size). */
  int (*create)(const GlsSpuCreateArgs* args, char* error, size_t error_size);
  /* Called once at chain teardown (process exit or server stop), first SPU first, so a
   * SPU may still flush into its child. May be NULL. */
  void (*destroy)(void);
  uint32_t flags; /* GLS_SPU_* */
} GlsSpuDescriptor;

/* The SPU keeps no global state, so one library may serve several chain positions. */
#define GLS_SPU_MULTI_INSTANCE 1u

typedef const GlsSpuDescriptor* (*GlsSpuEntryFn)(void);

#ifdef __cplusplus
}
#define GLS_SPU_EXPORT extern "C" __attribute__((visibility("default")))
#else
#define GLS_SPU_EXPORT __attribute__((visibility("default")))
#endif

#endif
