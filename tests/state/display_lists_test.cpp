// Display lists against Mesa (beyond the random differential): which tracked commands Mesa
// compiles and which it executes at once (every command of the random calls, in
// GL_COMPILE, then called), the list commands' errors, GL_LIST_INDEX/GL_LIST_MODE,
// Mesa's nesting limit, glCallLists's types and list base, and pointer arguments copied
// at compile time.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <string>

#include "glstream/state/context.h"
#include "tracked_mesa_test.h"

namespace gls::state::test {
namespace {

class StateDisplayLists : public TrackedMesaTest {
 protected:
  // Both sides' GL_LIST_INDEX and GL_LIST_MODE, and the last call's errors.
  void expect_same_lists_state(const std::string& step) {
    for (GLenum pname : {GL_LIST_INDEX, GL_LIST_MODE}) {
      GLint mesa = -1, mine = -2;
      gl->glGetIntegerv(pname, &mesa);
      EXPECT_TRUE(t.get_integerv(pname, &mine)) << step;
      EXPECT_EQ(mesa, mine) << step << ": " << gls_enum_name(pname, nullptr);
    }
    EXPECT_EQ(gl->glGetError(), t.get_error()) << step;
  }
  // A new real context and tracker, the pool objects as the random differential starts them.
  bool restart(std::string& error) {
    current_tracking() = {};
    real = RealGl{};
    if (!open_real_gl(real, 1, error)) return false;
    gl = &real.mesa->gl();
    t = fresh_context();
    current_tracking() = {&t, gl};
    reset_texture_objects(track, real.pools, t);
    if (!remake_pool_vertex_arrays(track, real.pools, error) || !remake_pool_framebuffers(*gl, track, real.pools, error))
      return false;
    while (gl->glGetError() != GL_NO_ERROR) {
    }
    t.get_error();
    return true;
  }
  // Everything the random differential compares: values, then objects.
  std::string compare_everything() {
    std::string diff = compare_state(*gl, t);
    if (diff.empty()) diff = compare_raster_position(*gl, t);
    if (diff.empty()) diff = compare_texture_objects(*gl, t, real.pools);
    if (diff.empty()) diff = compare_buffer_objects(*gl, t, real.pools);
    if (diff.empty()) diff = compare_vertex_arrays(*gl, t, real.pools);
    if (diff.empty()) diff = compare_framebuffer_objects(*gl, t, real.pools);
    return diff;
  }
};

// The oracle of display_lists.py: every command of the random calls, a few calls at a
// time, compiled with GL_COMPILE (a command Mesa executes at once changes its state and
// not the tracker's if the table says "compiled"; one Mesa compiles changes the tracker's
// alone if the table says "executed at once"), then the list called (both execute it).
// A list the tracker could not record (the packer refused a call) leaves the tracker's
// values unknown: Mesa is given the tracker's state again and the round not compared.
TEST_F(StateDisplayLists, EveryTrackedCommandIsClassifiedAsMesaDoes) {
  const int rounds = int(env_or("GLS_LIST_ROUNDS", 4));
  std::string error;
  ASSERT_TRUE(restart(error)) << error;
  ASSERT_EQ(compare_everything(), "");
  int compared = 0, lost = 0;
  std::set<std::string> lost_commands;
  std::string misclassified, first_diff;
  std::string replayed_otherwise, first_replay_diff;
  for (int kind = 0; kind < random_call_kinds(); ++kind) {
    const std::string name = random_call_name(kind);
    for (int round = 0; round < 2 * rounds; ++round) {
      RandomArgs r(uint64_t(kind) * 1000 + uint64_t(round), real.pools);
      // Half the rounds in GL_COMPILE_AND_EXECUTE: executed as compiled, and again at the call.
      const GLenum mode = round % 2 ? GL_COMPILE_AND_EXECUTE : GL_COMPILE;
      // (The modelview from the identity: a list executed twice after a few rounds
      // takes matrices past the float range.)
      track->glMatrixMode(GL_MODELVIEW);
      track->glLoadIdentity();
      track->glNewList(1, mode);
      std::string diff;
      bool lost_while_compiling = false;  // (display_lists.py LOST_IF)
      for (int k = 0; k < 4; ++k) {
        random_call_of_kind(kind, r, track);
        lost_while_compiling = t.take_lost_list() || lost_while_compiling;
        const GLenum mesa_error = gl->glGetError(), mine = t.get_error();
        if (mesa_error != mine && diff.empty() && !lost_while_compiling)
          diff = "glGetError while compiling: mesa " + std::to_string(mesa_error) + ", tracker " + std::to_string(mine) + "\n";
      }
      track->glEndList();
      const bool inexact = t.take_inexact_pop() || lost_while_compiling;
      if (diff.empty() && !inexact) diff = compare_everything();
      if (!diff.empty()) {
        // Mesa executed what the tracker compiled, or compiled what it executed.
        misclassified += std::string(" ") + name + (mode == GL_COMPILE ? "" : "(GL_COMPILE_AND_EXECUTE)");
        if (!first_diff.size() || std::getenv("GLS_LIST_ALL")) first_diff += name + ":\n" + diff.substr(0, 400) + replay_text(round, r, "round");
        ASSERT_TRUE(restart(error)) << error;  // a new Mesa context: no failure leaks into the next command
        break;
      }
      track->glCallList(1);
      const GLenum mesa_error = gl->glGetError(), mine = t.get_error();
      if (t.take_lost_list() || t.take_inexact_pop() || inexact) {
        ++lost;
        lost_commands.insert(name);
        ASSERT_TRUE(restart(error)) << error;  // the tracker no longer knows Mesa's state
        continue;
      }
      diff = compare_everything();
      if (mesa_error != mine)
        diff = "glGetError after glCallList: mesa " + std::to_string(mesa_error) + ", tracker " + std::to_string(mine) + "\n";
      if (!diff.empty()) {
        // The list executed differently: a Mesa quirk its replay does not mirror.
        replayed_otherwise += std::string(" ") + name + (mode == GL_COMPILE ? "" : "(GL_COMPILE_AND_EXECUTE)");
        if (!first_replay_diff.size() || std::getenv("GLS_LIST_ALL"))
          first_replay_diff += name + ":\n" + diff.substr(0, 400) + replay_text(round, r, "round");
        ASSERT_TRUE(restart(error)) << error;  // a new Mesa context: no failure leaks into the next command
        break;
      }
      ++compared;
    }
  }
  EXPECT_EQ(misclassified, "") << "differ after their compilation (display_lists.py classifies them wrongly); the first:\n"
                               << first_diff;
  EXPECT_EQ(replayed_otherwise, "") << "differ when their list is called; the first:\n" << first_replay_diff;
  std::printf("%d commands, %d lists compared, %d not followed (", random_call_kinds(), compared, lost);
  for (const std::string& n : lost_commands) std::printf(" %s", n.c_str());
  std::printf(" )\n");
  EXPECT_GT(compared, 4 * lost);
}

TEST_F(StateDisplayLists, ErrorsAndListStateAsMesa) {
  expect_same_lists_state("defaults");
  track->glEndList();
  expect_same_lists_state("glEndList outside a list");
  track->glNewList(0, GL_COMPILE);
  expect_same_lists_state("glNewList(0)");
  track->glNewList(1, GL_RENDER);
  expect_same_lists_state("glNewList(1, GL_RENDER)");
  track->glNewList(0, GL_RENDER);
  expect_same_lists_state("glNewList(0, GL_RENDER)");
  track->glNewList(3, GL_COMPILE_AND_EXECUTE);
  expect_same_lists_state("glNewList(3, GL_COMPILE_AND_EXECUTE)");
  track->glNewList(4, GL_COMPILE);
  expect_same_lists_state("nested glNewList");
  track->glNewList(0, GL_RENDER);
  expect_same_lists_state("nested glNewList(0, GL_RENDER)");
  track->glLineWidth(3);
  track->glCallLists(-1, GL_BYTE, nullptr);
  expect_same_lists_state("glCallLists(-1) compiled and executed");
  track->glEndList();
  expect_same_lists_state("glEndList");
  track->glDeleteLists(1, -1);
  expect_same_lists_state("glDeleteLists(1, -1)");
  track->glCallLists(-1, GL_DOUBLE, nullptr);
  expect_same_lists_state("glCallLists(-1, GL_DOUBLE)");
  const GLubyte names[] = {3, 3};
  track->glCallLists(2, GL_DOUBLE, names);
  expect_same_lists_state("glCallLists(2, GL_DOUBLE)");
  track->glCallLists(2, GL_UNSIGNED_BYTE, nullptr);
  expect_same_lists_state("glCallLists(2, GL_UNSIGNED_BYTE, NULL)");
  track->glCallLists(0, GL_DOUBLE, names);
  expect_same_lists_state("glCallLists(0, GL_DOUBLE)");
  // A list's errors are raised where it executes.
  track->glNewList(5, GL_COMPILE);
  track->glDepthFunc(GL_RENDER);
  track->glDeleteLists(1, -1);  // executed at once
  expect_same_lists_state("an invalid call compiled, glDeleteLists executed");
  track->glEndList();
  track->glCallList(5);
  expect_same_lists_state("the list's error at its call");
  track->glCallList(3);
  expect_same_lists_state("a list compiled with a nested glNewList");
  track->glNewList(6, GL_COMPILE);
  track->glNewList(7, GL_COMPILE_AND_EXECUTE);
  expect_same_lists_state("nested glNewList in GL_COMPILE");
  track->glEndList();
  track->glCallList(6);
  expect_same_lists_state("a GL_COMPILE list compiled with a nested glNewList");
  EXPECT_EQ(compare_state(*gl, t), "");
}

// glGenLists's names are empty lists for glIsList (the tracker takes GL's names: Mesa's
// are above the largest it ever held), a list glNewList compiles is one only at
// glEndList, glGenLists executes at once while compiling, glDeleteLists removes both kinds.
TEST_F(StateDisplayLists, GenListsAndIsListAsMesa) {
  const auto expect_same_lists = [&](const std::string& step) {
    expect_same_lists_state(step);
    EXPECT_EQ(compare_lists(*gl, t), "") << step;
    EXPECT_EQ(gl->glGetError(), t.get_error()) << step;
  };
  const GLuint first = track->glGenLists(3);
  EXPECT_NE(first, 0u);
  expect_same_lists("glGenLists(3)");
  GLboolean mine = GL_FALSE;
  EXPECT_TRUE(t.is_list(first + 2, &mine));
  EXPECT_EQ(mine, GL_TRUE);  // (Mesa's answer too: compare_lists)
  EXPECT_EQ(track->glGenLists(-1), 0u);
  expect_same_lists("glGenLists(-1)");
  EXPECT_EQ(track->glGenLists(0), 0u);
  expect_same_lists("glGenLists(0)");
  track->glNewList(first + 5, GL_COMPILE);
  GLboolean compiling = GL_TRUE;
  EXPECT_TRUE(t.is_list(first + 5, &compiling));
  EXPECT_EQ(compiling, gl->glIsList(first + 5));  // (no list until glEndList)
  const GLuint during = track->glGenLists(2);
  EXPECT_NE(during, 0u);
  expect_same_lists("glIsList and glGenLists while compiling");
  track->glEndList();
  expect_same_lists("glEndList");
  track->glCallList(first + 1);  // an empty list: nothing
  track->glCallList(first + 5);
  expect_same_lists("the lists called");
  track->glDeleteLists(first + 1, 5);
  expect_same_lists("glDeleteLists of generated and compiled lists");
  track->glGenLists(1);
  expect_same_lists("glGenLists after glDeleteLists");
  t.leave_objects_to_gl();  // a share group: GL answers
  EXPECT_FALSE(t.is_list(first, &mine));
}

// Mesa executes 64 levels of nested lists (GL_MAX_LIST_NESTING) and ignores deeper calls;
// each list translates the modelview once, so its translation counts the lists executed.
TEST_F(StateDisplayLists, NestingLimitIsMesas) {
  GLint nesting = 0;
  gl->glGetIntegerv(GL_MAX_LIST_NESTING, &nesting);
  EXPECT_EQ(nesting, kMaxListNesting);
  for (GLuint name = 1; name <= 70; ++name) {
    track->glNewList(name, GL_COMPILE);
    track->glTranslatef(1, 0, 0);
    track->glCallList(name + 1);
    track->glEndList();
  }
  expect_same_lists_state("lists compiled");
  track->glCallList(1);
  expect_same_lists_state("called");
  EXPECT_EQ(compare_state(*gl, t), "");
  EXPECT_EQ(t.values().modelview_top[12], GLfloat(kMaxListNesting));
  // A list calling itself stops at the same depth.
  track->glLoadIdentity();
  track->glNewList(100, GL_COMPILE);
  track->glTranslatef(0, 1, 0);
  track->glCallList(100);
  track->glEndList();
  track->glCallList(100);
  EXPECT_EQ(compare_state(*gl, t), "");
  EXPECT_EQ(t.values().modelview_top[13], GLfloat(kMaxListNesting));
}

// glCallLists: every type with the list base, a base that a called list changes (read
// once, before the first list), unknown names ignored, deleted lists gone, a list that
// replaces itself while it compiles (the old one runs until glEndList).
TEST_F(StateDisplayLists, CallListsTypesAndBaseAsMesa) {
  for (GLuint name = 11; name <= 14; ++name) {
    track->glNewList(name, GL_COMPILE);
    track->glTranslatef(GLfloat(name), 0, 0);
    if (name == 12) track->glListBase(1);
    track->glEndList();
  }
  const GLenum types[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT,
                          GL_FLOAT, GL_2_BYTES, GL_3_BYTES, GL_4_BYTES};
  for (GLenum type : types) {
    uint8_t bytes[64] = {};
    const int offsets[] = {1, 2, 3, 9, -1};  // base 10: lists 11, 12 (base 1 after it), 13, 19, 9
    for (int i = 0; i < 5; ++i) {
      switch (type) {
        case GL_BYTE: case GL_UNSIGNED_BYTE: bytes[i] = uint8_t(offsets[i]); break;
        case GL_SHORT: case GL_UNSIGNED_SHORT: reinterpret_cast<GLshort*>(bytes)[i] = GLshort(offsets[i]); break;
        case GL_FLOAT: reinterpret_cast<GLfloat*>(bytes)[i] = GLfloat(offsets[i]) + 0.75f; break;
        case GL_2_BYTES: bytes[2 * i] = uint8_t(offsets[i] >> 8), bytes[2 * i + 1] = uint8_t(offsets[i]); break;
        case GL_3_BYTES: bytes[3 * i + 1] = uint8_t(offsets[i] >> 8), bytes[3 * i + 2] = uint8_t(offsets[i]); break;
        case GL_4_BYTES: bytes[4 * i] = uint8_t(offsets[i] >> 24), bytes[4 * i + 3] = uint8_t(offsets[i]); break;
        default: reinterpret_cast<GLint*>(bytes)[i] = offsets[i]; break;
      }
    }
    track->glLoadIdentity();
    track->glListBase(10);
    track->glCallLists(5, type, bytes);
    const std::string step = std::string("glCallLists of ") + gls_enum_name(type, nullptr);
    expect_same_lists_state(step);
    EXPECT_EQ(compare_state(*gl, t), "") << step;
  }
  track->glDeleteLists(12, 2);
  track->glLoadIdentity();
  track->glCallList(12);
  track->glCallList(13);
  track->glCallList(14);
  EXPECT_EQ(compare_state(*gl, t), "") << "deleted lists";
  track->glNewList(14, GL_COMPILE_AND_EXECUTE);
  track->glCallList(14);  // the old list 14
  track->glScalef(2, 2, 2);
  track->glEndList();
  track->glCallList(14);
  EXPECT_EQ(compare_state(*gl, t), "") << "a list replaced while it compiles";
  // A range past the lists deletes every list (Mesa loops over the range; the tracker
  // walks its lists).
  track->glDeleteLists(1, 1000000);
  track->glLoadIdentity();
  track->glCallList(11);
  track->glCallList(14);
  expect_same_lists_state("glDeleteLists of everything");
  EXPECT_EQ(compare_state(*gl, t), "");
}

// GL reads pointer arguments when it compiles: the values at glLightfv's compilation
// count, not those at the call; GL_COMPILE_AND_EXECUTE applies at once and again later.
TEST_F(StateDisplayLists, PointerArgumentsAreCopiedAtCompileTime) {
  GLfloat color[4] = {0.25f, 0.5f, 0.75f, 1};
  track->glNewList(1, GL_COMPILE);
  track->glLightfv(GL_LIGHT1, GL_DIFFUSE, color);
  track->glMaterialfv(GL_FRONT, GL_AMBIENT, color);
  track->glEndList();
  color[0] = 1;
  expect_same_lists_state("compiled");
  EXPECT_EQ(compare_state(*gl, t), "");
  track->glCallList(1);
  expect_same_lists_state("called");
  EXPECT_EQ(compare_state(*gl, t), "");
  track->glNewList(2, GL_COMPILE_AND_EXECUTE);
  track->glColor4f(0.5f, 0.25f, 0, 1);
  track->glEnable(GL_LIGHTING);
  track->glEndList();
  expect_same_lists_state("compiled and executed");
  EXPECT_EQ(compare_state(*gl, t), "");
  track->glDisable(GL_LIGHTING);
  track->glColor4f(1, 1, 1, 1);
  track->glCallList(2);
  EXPECT_EQ(compare_state(*gl, t), "");
}

// A call the packer cannot record (a pixel upload through the client-memory path) makes
// the list not followed: calling it is flagged, and so is any call in a share group
// whose lists the tracker does not see.
TEST_F(StateDisplayLists, UnrecordedCallsAndSharedListsAreFlagged) {
  track->glNewList(1, GL_COMPILE);
  const GLubyte pixel[4] = {1, 2, 3, 4};
  track->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  track->glEndList();
  EXPECT_FALSE(t.take_lost_list());
  track->glCallList(1);
  EXPECT_TRUE(t.take_lost_list());
  EXPECT_FALSE(t.take_lost_list());
  Context shared = fresh_context();
  shared.leave_objects_to_gl();
  shared.glCallList(7);
  EXPECT_TRUE(shared.take_lost_list());
}

}  // namespace
}  // namespace gls::state::test
