// Generic interception: a libffi closure per slot, built from the API model's signature,
// hands the call to a handler as (function id, argument pointers). Also fills empty
// slots with closures that report the call instead of crashing.
//
// libffi widens small integer return values to ffi_arg in both directions; the handler
// and the forwarded callee see the value at its natural width, and this file converts.
#include <ffi.h>
#include <fmt/format.h>

#include <array>
#include <map>
#include <atomic>
#include <cstring>
#include <memory>
#include <mutex>
#include <vector>

#include "glstream/gl_api_info.h"
#include "loader_internal.h"

namespace gls {
namespace {

ffi_type* ffi_type_of(GlsValueKind kind) {
  switch (kind) {
    case GLS_KIND_VOID: return &ffi_type_void;
    case GLS_KIND_BOOLEAN:
    case GLS_KIND_UINT8: return &ffi_type_uint8;
    case GLS_KIND_INT8: return &ffi_type_sint8;
    case GLS_KIND_INT16: return &ffi_type_sint16;
    case GLS_KIND_UINT16: return &ffi_type_uint16;
    case GLS_KIND_INT32: return &ffi_type_sint32;
    case GLS_KIND_UINT32:
    case GLS_KIND_ENUM:
    case GLS_KIND_BITFIELD: return &ffi_type_uint32;
    case GLS_KIND_INT64: return &ffi_type_sint64;
    case GLS_KIND_UINT64: return &ffi_type_uint64;
    case GLS_KIND_FLOAT: return &ffi_type_float;
    case GLS_KIND_DOUBLE: return &ffi_type_double;
    case GLS_KIND_POINTER: return &ffi_type_pointer;
  }
  return &ffi_type_pointer;
}

bool widened(GlsValueKind kind) {
  switch (kind) {
    case GLS_KIND_BOOLEAN: case GLS_KIND_UINT8: case GLS_KIND_INT8: case GLS_KIND_INT16:
    case GLS_KIND_UINT16: case GLS_KIND_INT32: case GLS_KIND_UINT32: case GLS_KIND_ENUM:
    case GLS_KIND_BITFIELD: return true;
    default: return false;
  }
}

size_t natural_size(GlsValueKind kind) { return kind == GLS_KIND_VOID ? 0 : ffi_type_of(kind)->size; }

// From a natural-width value to libffi's widened return slot, sign-correct.
void widen(GlsValueKind kind, const void* natural, void* ffi_ret) {
  ffi_arg out = 0;
  switch (kind) {
    case GLS_KIND_INT8: out = static_cast<ffi_arg>(static_cast<ffi_sarg>(*static_cast<const int8_t*>(natural))); break;
    case GLS_KIND_INT16: out = static_cast<ffi_arg>(static_cast<ffi_sarg>(*static_cast<const int16_t*>(natural))); break;
    case GLS_KIND_INT32: out = static_cast<ffi_arg>(static_cast<ffi_sarg>(*static_cast<const int32_t*>(natural))); break;
    default: std::memcpy(&out, natural, natural_size(kind)); break;  // unsigned: zero-extended
  }
  std::memcpy(ffi_ret, &out, sizeof out);
}

struct Signature {
  ffi_cif cif;
  std::vector<ffi_type*> args;
  GlsValueKind ret_kind;
};

const Signature& signature(GlsFunctionId id) {
  static std::array<std::atomic<Signature*>, GLS_FUNCTION_COUNT> cache{};
  static std::mutex mutex;
  if (Signature* s = cache[id].load(std::memory_order_acquire)) return *s;
  std::lock_guard lock(mutex);
  if (Signature* s = cache[id].load(std::memory_order_relaxed)) return *s;
  auto* s = new Signature;  // kept for the process lifetime: closures refer to it
  const GlsFunctionInfo& f = gls_function_table[id];
  for (uint32_t i = 0; i < f.param_count; ++i) s->args.push_back(ffi_type_of(gls_param_table[f.first_param + i].kind));
  s->ret_kind = f.return_kind;
  if (ffi_prep_cif(&s->cif, FFI_DEFAULT_ABI, f.param_count, ffi_type_of(f.return_kind), s->args.data()) != FFI_OK) {
    log_message(GLS_LOG_ERROR, fmt::format("libffi cannot describe {}", f.name));
    std::abort();
  }
  cache[id].store(s, std::memory_order_release);
  return *s;
}

struct Closure {
  GlsFunctionId id;
  GlsCallHandler handler;
  void* user_data;
};

// Closures belong to the table whose slot they fill, and are freed with it
// (release_closures), so building and destroying chains does not leak.
struct OwnedClosure {
  ffi_closure* closure;
  Closure* data;
};
std::mutex owned_mutex;
std::multimap<const GlsDispatch*, OwnedClosure> owned_closures;

void trampoline(ffi_cif*, void* ret, void** args, void* user) {
  auto* c = static_cast<Closure*>(user);
  GlsValueKind kind = gls_function_table[c->id].return_kind;
  alignas(8) unsigned char result[8] = {};
  GlsCall call{c->id, args, kind == GLS_KIND_VOID ? nullptr : result};
  c->handler(c->user_data, &call);
  if (kind == GLS_KIND_VOID) return;
  if (widened(kind))
    widen(kind, result, ret);
  else
    std::memcpy(ret, result, natural_size(kind));
}

void* make_closure(const GlsDispatch* owner, GlsFunctionId id, GlsCallHandler handler, void* user_data) {
  const Signature& sig = signature(id);
  void* code = nullptr;
  auto* closure = static_cast<ffi_closure*>(ffi_closure_alloc(sizeof(ffi_closure), &code));
  if (!closure) return nullptr;
  auto* data = new Closure{id, handler, user_data};
  if (ffi_prep_closure_loc(closure, const_cast<ffi_cif*>(&sig.cif), trampoline, data, code) != FFI_OK) {
    ffi_closure_free(closure);
    delete data;
    return nullptr;
  }
  std::lock_guard lock(owned_mutex);
  owned_closures.emplace(owner, OwnedClosure{closure, data});
  return code;
}

// Reports a call to an empty slot once per function, then returns zero.
struct MissingSlot {
  std::string spu;
  std::array<std::atomic<bool>, GLS_FUNCTION_COUNT> reported{};
};
std::multimap<const GlsDispatch*, std::unique_ptr<MissingSlot>> owned_missing;  // under owned_mutex

void report_missing(void* user, const GlsCall* call) {
  auto* m = static_cast<MissingSlot*>(user);
  if (!m->reported[call->function].exchange(true))
    log_message(GLS_LOG_WARNING, fmt::format("{} was called, but SPU '{}' provides no implementation of it; "
                                             "calls are ignored",
                                             gls_function_table[call->function].name, m->spu));
}

}  // namespace

long intercept_slots(GlsDispatch* table, const char* const* functions, GlsCallHandler handler, void* user_data,
                     GlsDispatch* forward_to) {
  if (forward_to) std::memcpy(forward_to, table, sizeof(GlsDispatch));
  void** slots = dispatch_slots(table);
  std::vector<int> ids;
  bool all = functions && functions[0] && std::strcmp(functions[0], "*") == 0;
  if (all) {
    for (int i = 0; i < GLS_FUNCTION_COUNT; ++i) ids.push_back(i);
  } else {
    for (const char* const* name = functions; name && *name; ++name) {
      int id = gls_function_lookup(*name);
      if (id < 0) {
        log_message(GLS_LOG_ERROR, fmt::format("cannot intercept '{}': not a command of the GL registry", *name));
        return -1;
      }
      ids.push_back(id);
    }
  }
  long count = 0;
  for (int id : ids) {
    void* code = make_closure(table, static_cast<GlsFunctionId>(id), handler, user_data);
    if (!code) {
      log_message(GLS_LOG_ERROR, fmt::format("libffi could not allocate a closure for {}", gls_function_table[id].name));
      return -1;
    }
    slots[id] = code;
    ++count;
  }
  return count;
}

void forward_call(const GlsDispatch* table, const GlsCall* call) {
  void* fn = dispatch_slots(table)[call->function];
  if (!fn) return;
  const Signature& sig = signature(call->function);
  ffi_arg widened_ret = 0;
  alignas(8) unsigned char natural[8] = {};
  bool is_void = sig.ret_kind == GLS_KIND_VOID;
  void* ret = widened(sig.ret_kind) ? static_cast<void*>(&widened_ret) : static_cast<void*>(natural);
  ffi_call(const_cast<ffi_cif*>(&sig.cif), FFI_FN(fn), is_void ? nullptr : ret, call->args);
  if (is_void || !call->result) return;
  if (widened(sig.ret_kind))
    std::memcpy(call->result, &widened_ret, natural_size(sig.ret_kind));  // little-endian: low bytes first
  else
    std::memcpy(call->result, natural, natural_size(sig.ret_kind));
}

void fill_missing_slots(GlsDispatch* table, const std::string& spu_name) {
  void** slots = dispatch_slots(table);
  MissingSlot* missing = nullptr;
  for (int id = 0; id < GLS_FUNCTION_COUNT; ++id) {
    if (slots[id]) continue;
    if (!missing) {
      auto owned = std::make_unique<MissingSlot>();
      owned->spu = spu_name;
      missing = owned.get();
      std::lock_guard lock(owned_mutex);
      owned_missing.emplace(table, std::move(owned));
    }
    slots[id] = make_closure(table, static_cast<GlsFunctionId>(id), report_missing, missing);
  }
}

void release_closures(const GlsDispatch* table) {
  std::lock_guard lock(owned_mutex);
  auto [first, last] = owned_closures.equal_range(table);
  for (auto it = first; it != last; ++it) {
    ffi_closure_free(it->second.closure);
    delete it->second.data;
  }
  owned_closures.erase(first, last);
  owned_missing.erase(table);
}

}  // namespace gls
