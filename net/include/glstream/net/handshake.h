// The handshake that opens every connection (docs/wire-protocol.md §4a, docs/network.md).
//
// The client sends wire.Hello; the server checks it against its own and answers
// wire.HelloReply (same layout) or wire.Error naming both sides' versions and hashes.
// Both records are ordinary 8-aligned wire records, so a file (glstream record) can
// start with the same Hello.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "glstream/net/gl_constants.h"
#include "glstream/net/job_id.h"
#include "glstream/result.h"

namespace gls::net {

constexpr uint32_t kHelloMagic = 0x534C4720;  // "GLS "
// Bumped on any change to the record/message format (wire-protocol §1-§3) or to this file.
// 2: the HelloReply carries the server's constant GL state (gl_constants.h).
// 3: wire.Run (opcode 9) shares one header among consecutive scalar-only calls (wire-protocol §2a).
// 4: the Hello carries the client's rank and rank count (a parallel job's GLSTREAM_RANK/_RANKS).
// 5: the Hello carries the client's job id (GLSTREAM_JOB, job_id.h).
// 6: a probed query's reply ends with its written map (wire-protocol §3a).
constexpr uint32_t kProtocolVersion = 6;
constexpr uint32_t kMaxPeerNameBytes = 1024;
constexpr uint32_t kMaxRanks = 1u << 20;  // ranks of one parallel job (a sanity bound on untrusted input)

struct Limits {
  uint64_t max_record_bytes = 0;
  uint64_t max_message_bytes = 0;
  uint64_t max_chunk_bytes = 0;
  uint64_t max_names = 0;
};

struct Hello {
  uint32_t magic = kHelloMagic;
  uint32_t protocol_version = kProtocolVersion;
  uint64_t opcode_table_hash = 0;  // GLS_WIRE_OPCODE_TABLE_HASH
  uint32_t opcode_count = 0;       // GLS_WIRE_OPCODE_COUNT (diagnostics)
  uint64_t api_hash = 0;           // GLS_API_HASH (informative)
  Limits limits;
  // Groups one client process's connections (one per app thread) on the server:
  // they share contexts, windows and object names. 0 in a HelloReply.
  uint64_t process_token = 0;
  // A client of a parallel job (glstream run with count = N: GLSTREAM_RANK, GLSTREAM_RANKS):
  // its rank 0..ranks-1 and the job's rank count; ranks 0: not part of a job. The server
  // waits for every rank before it takes a missing one for dead (docs/network.md §7).
  // 0 in a HelloReply.
  uint32_t rank = 0;
  uint32_t ranks = 0;
  // The job the client belongs to (job_id.h): the server keeps each job's barriers,
  // semaphores and ranks apart. Empty in a HelloReply, and for ranks set by hand.
  JobId job;
  std::string peer_name;  // "glxgears[1234]@host thread 2" / "server 'render' on host"
  // HelloReply only: the server's strings and implementation limits, after the name.
  GlConstants constants;
};

// This build's Hello with the given name and token (limits from wire_format.h).
Hello local_hello(std::string peer_name, uint64_t process_token);

// Encodes as a wire.Hello (opcode 5) or wire.HelloReply (opcode 6) record.
std::vector<uint8_t> encode_hello(const Hello& hello, bool reply);
// Decodes a record produced by encode_hello; untrusted input, fully checked.
Result<Hello> decode_hello(std::span<const uint8_t> record, bool reply);

// Ok when `peer` may talk to `self`: same magic, protocol version and opcode-table hash.
// Otherwise the error names both values and both sides, e.g. "opcode table fef2... (this
// server, 3006 opcodes) differs from 9c02... (client 'app[12]@h', 3001 opcodes): rebuild
// one of them". `self_role`/`peer_role` are "server"/"client".
Result<void> check_compatible(const Hello& self, const Hello& peer, const char* self_role, const char* peer_role);

}  // namespace gls::net
