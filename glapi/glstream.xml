<?xml version="1.0" encoding="UTF-8"?>
<!-- glstream's own commands, in gl.xml's format so the generator treats them like any
     GL command: each gets a dispatch slot, a passthrough entry, an info record and a
     GetProcAddress name.

     - The parallel API (glBarrier*CR, glSemaphore*CR) keeps Chromium's names, so parallel
       apps written for Chromium run unchanged; apps reach it through glXGetProcAddress.
     - The window/context commands (gls*) are how the interposer's GLX tells the chain
       about contexts, drawables and frames. Their ids are allocated by the caller, so
       none of them needs a reply. Attribute lists are GLS_* name/value pairs ending in 0.
       They are not exported to applications. -->
<registry>
  <enums namespace="GLS" group="GlsAttribute">
    <enum value="0x0000" name="GLS_NONE"/>
    <enum value="0x7001" name="GLS_RED_SIZE"/>
    <enum value="0x7002" name="GLS_GREEN_SIZE"/>
    <enum value="0x7003" name="GLS_BLUE_SIZE"/>
    <enum value="0x7004" name="GLS_ALPHA_SIZE"/>
    <enum value="0x7005" name="GLS_DEPTH_SIZE"/>
    <enum value="0x7006" name="GLS_STENCIL_SIZE"/>
    <enum value="0x7007" name="GLS_DOUBLEBUFFER"/>
    <enum value="0x7008" name="GLS_ACCUM_SIZE"/>
    <enum value="0x7009" name="GLS_SAMPLES"/>
    <enum value="0x700A" name="GLS_STEREO"/>
    <enum value="0x7010" name="GLS_CONTEXT_MAJOR_VERSION"/>
    <enum value="0x7011" name="GLS_CONTEXT_MINOR_VERSION"/>
    <enum value="0x7012" name="GLS_CONTEXT_PROFILE_CORE"/>
    <enum value="0x7013" name="GLS_CONTEXT_FLAGS"/>
    <enum value="0x7020" name="GLS_WINDOW_WIDTH"/>
    <enum value="0x7021" name="GLS_WINDOW_HEIGHT"/>
    <enum value="0x7022" name="GLS_WINDOW_IS_PBUFFER"/>
  </enums>
  <!-- Which array a glsClientArray* record sets: the fixed-function arrays use their GL
       enums (GL_VERTEX_ARRAY, GL_TEXTURE_COORD_ARRAY, ...); generic attributes use these,
       one per glVertexAttrib*Pointer flavour. -->
  <enums namespace="GLS" group="GlsClientArray">
    <enum value="0x7100" name="GLS_GENERIC_ARRAY"/>
    <enum value="0x7101" name="GLS_GENERIC_INTEGER_ARRAY"/>
    <enum value="0x7102" name="GLS_GENERIC_LONG_ARRAY"/>
  </enums>
  <commands namespace="GL">
    <command>
      <proto>void <name>glBarrierCreateCR</name></proto>
      <param><ptype>GLuint</ptype> <name>name</name></param>
      <param><ptype>GLuint</ptype> <name>count</name></param>
    </command>
    <command>
      <proto>void <name>glBarrierDestroyCR</name></proto>
      <param><ptype>GLuint</ptype> <name>name</name></param>
    </command>
    <command>
      <proto>void <name>glBarrierExecCR</name></proto>
      <param><ptype>GLuint</ptype> <name>name</name></param>
    </command>
    <command>
      <proto>void <name>glSemaphoreCreateCR</name></proto>
      <param><ptype>GLuint</ptype> <name>name</name></param>
      <param><ptype>GLuint</ptype> <name>count</name></param>
    </command>
    <command>
      <proto>void <name>glSemaphoreDestroyCR</name></proto>
      <param><ptype>GLuint</ptype> <name>name</name></param>
    </command>
    <command>
      <proto>void <name>glSemaphorePCR</name></proto>
      <param><ptype>GLuint</ptype> <name>name</name></param>
    </command>
    <command>
      <proto>void <name>glSemaphoreVCR</name></proto>
      <param><ptype>GLuint</ptype> <name>name</name></param>
    </command>
    <command>
      <proto>void <name>glsContextCreate</name></proto>
      <param><ptype>GLuint</ptype> <name>context</name></param>
      <param><ptype>GLuint</ptype> <name>shareContext</name></param>
      <param len="attribList" group="GlsAttribute">const <ptype>GLint</ptype> *<name>attribList</name></param>
    </command>
    <command>
      <proto>void <name>glsContextDestroy</name></proto>
      <param><ptype>GLuint</ptype> <name>context</name></param>
    </command>
    <command>
      <proto>void <name>glsWindowCreate</name></proto>
      <param><ptype>GLuint</ptype> <name>window</name></param>
      <param><ptype>GLuint64</ptype> <name>nativeWindow</name></param>
      <param len="COMPSIZE(displayName)">const <ptype>GLchar</ptype> *<name>displayName</name></param>
      <param len="attribList" group="GlsAttribute">const <ptype>GLint</ptype> *<name>attribList</name></param>
    </command>
    <command>
      <proto>void <name>glsWindowDestroy</name></proto>
      <param><ptype>GLuint</ptype> <name>window</name></param>
    </command>
    <command>
      <proto>void <name>glsWindowSize</name></proto>
      <param><ptype>GLuint</ptype> <name>window</name></param>
      <param><ptype>GLint</ptype> <name>width</name></param>
      <param><ptype>GLint</ptype> <name>height</name></param>
    </command>
    <command>
      <proto>void <name>glsWindowPosition</name></proto>
      <param><ptype>GLuint</ptype> <name>window</name></param>
      <param><ptype>GLint</ptype> <name>x</name></param>
      <param><ptype>GLint</ptype> <name>y</name></param>
    </command>
    <command>
      <proto>void <name>glsWindowShow</name></proto>
      <param><ptype>GLuint</ptype> <name>window</name></param>
      <param><ptype>GLboolean</ptype> <name>visible</name></param>
    </command>
    <command>
      <proto>void <name>glsMakeCurrent</name></proto>
      <param><ptype>GLuint</ptype> <name>drawWindow</name></param>
      <param><ptype>GLuint</ptype> <name>readWindow</name></param>
      <param><ptype>GLuint</ptype> <name>context</name></param>
    </command>
    <command>
      <proto>void <name>glsSwapBuffers</name></proto>
      <param><ptype>GLuint</ptype> <name>window</name></param>
    </command>
    <command>
      <proto>void <name>glsSwapInterval</name></proto>
      <param><ptype>GLuint</ptype> <name>window</name></param>
      <param><ptype>GLint</ptype> <name>interval</name></param>
    </command>
    <!-- Client-side memory (packer/client_memory, unpacker/client_memory): the client
         resolves its arrays, indices and pixels into these records; the server's
         client-memory layer turns them back into the GL calls the application made,
         pointing at the record's bytes. `opcode` names the application's command (a
         stable opcode, so the layer calls exactly that command). -->
    <command>
      <proto>void <name>glsClientArrayData</name></proto>
      <param group="GlsClientArray"><ptype>GLenum</ptype> <name>array</name></param>
      <param><ptype>GLuint</ptype> <name>index</name></param>
      <param><ptype>GLint</ptype> <name>size</name></param>
      <param><ptype>GLenum</ptype> <name>type</name></param>
      <param><ptype>GLboolean</ptype> <name>normalized</name></param>
      <param><ptype>GLsizei</ptype> <name>stride</name></param>
      <param><ptype>GLuint64</ptype> <name>firstByte</name></param>
      <param><ptype>GLsizeiptr</ptype> <name>bytes</name></param>
      <param len="bytes">const void *<name>data</name></param>
    </command>
    <command>
      <proto>void <name>glsClientArrayOffset</name></proto>
      <param group="GlsClientArray"><ptype>GLenum</ptype> <name>array</name></param>
      <param><ptype>GLuint</ptype> <name>index</name></param>
      <param><ptype>GLint</ptype> <name>size</name></param>
      <param><ptype>GLenum</ptype> <name>type</name></param>
      <param><ptype>GLboolean</ptype> <name>normalized</name></param>
      <param><ptype>GLsizei</ptype> <name>stride</name></param>
      <param><ptype>GLuint64</ptype> <name>offset</name></param>
    </command>
    <command>
      <proto>void <name>glsDrawElements</name></proto>
      <param><ptype>GLuint</ptype> <name>opcode</name></param>
      <param group="PrimitiveType"><ptype>GLenum</ptype> <name>mode</name></param>
      <param><ptype>GLsizei</ptype> <name>count</name></param>
      <param group="DrawElementsType"><ptype>GLenum</ptype> <name>type</name></param>
      <param><ptype>GLuint</ptype> <name>start</name></param>
      <param><ptype>GLuint</ptype> <name>end</name></param>
      <param><ptype>GLsizei</ptype> <name>instancecount</name></param>
      <param><ptype>GLint</ptype> <name>basevertex</name></param>
      <param><ptype>GLuint</ptype> <name>baseinstance</name></param>
      <param><ptype>GLuint64</ptype> <name>offset</name></param>
      <param><ptype>GLsizeiptr</ptype> <name>bytes</name></param>
      <param len="bytes">const void *<name>indices</name></param>
    </command>
    <!-- `texture` names the texture of the DSA uploads (glTextureSubImage*,
         glCompressedTextureSubImage*; `target` is then 0), 0 for the others. -->
    <command>
      <proto>void <name>glsPixelUpload</name></proto>
      <param><ptype>GLuint</ptype> <name>opcode</name></param>
      <param class="texture"><ptype>GLuint</ptype> <name>texture</name></param>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLint</ptype> <name>level</name></param>
      <param><ptype>GLint</ptype> <name>internalformat</name></param>
      <param><ptype>GLint</ptype> <name>xoffset</name></param>
      <param><ptype>GLint</ptype> <name>yoffset</name></param>
      <param><ptype>GLint</ptype> <name>zoffset</name></param>
      <param><ptype>GLsizei</ptype> <name>width</name></param>
      <param><ptype>GLsizei</ptype> <name>height</name></param>
      <param><ptype>GLsizei</ptype> <name>depth</name></param>
      <param><ptype>GLint</ptype> <name>border</name></param>
      <param group="PixelFormat"><ptype>GLenum</ptype> <name>format</name></param>
      <param group="PixelType"><ptype>GLenum</ptype> <name>type</name></param>
      <param><ptype>GLsizei</ptype> <name>imageSize</name></param>
      <param><ptype>GLfloat</ptype> <name>xorig</name></param>
      <param><ptype>GLfloat</ptype> <name>yorig</name></param>
      <param><ptype>GLfloat</ptype> <name>xmove</name></param>
      <param><ptype>GLfloat</ptype> <name>ymove</name></param>
      <param><ptype>GLuint64</ptype> <name>offset</name></param>
      <param><ptype>GLsizeiptr</ptype> <name>bytes</name></param>
      <param len="bytes">const void *<name>pixels</name></param>
    </command>
    <command>
      <proto>void <name>glsPixelPackOffset</name></proto>
      <param><ptype>GLuint</ptype> <name>opcode</name></param>
      <param class="texture"><ptype>GLuint</ptype> <name>texture</name></param>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLint</ptype> <name>level</name></param>
      <param><ptype>GLint</ptype> <name>x</name></param>
      <param><ptype>GLint</ptype> <name>y</name></param>
      <param><ptype>GLint</ptype> <name>z</name></param>
      <param><ptype>GLsizei</ptype> <name>width</name></param>
      <param><ptype>GLsizei</ptype> <name>height</name></param>
      <param><ptype>GLsizei</ptype> <name>depth</name></param>
      <param group="PixelFormat"><ptype>GLenum</ptype> <name>format</name></param>
      <param group="PixelType"><ptype>GLenum</ptype> <name>type</name></param>
      <param><ptype>GLsizei</ptype> <name>bufSize</name></param>
      <param><ptype>GLuint64</ptype> <name>offset</name></param>
    </command>
    <!-- Queries and draws whose pointer argument is an offset into a bound buffer
         (packer/client_memory sends these instead of the application's call while the
         buffer is bound) or whose output size only the server knows. -->
    <command>
      <proto>void <name>glsGetQueryObjectOffset</name></proto>
      <param><ptype>GLuint</ptype> <name>opcode</name></param>
      <param class="query"><ptype>GLuint</ptype> <name>id</name></param>
      <param group="QueryObjectParameterName"><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLuint64</ptype> <name>offset</name></param>
    </command>
    <!-- glGetUniform*v / glGetnUniform*v: the server knows the uniform's type, so it
         answers `written` (bytes of params it filled, at most 128: a dmat4) and params;
         bufSize is the application's (-1: a call without one). -->
    <command>
      <proto>void <name>glsGetUniform</name></proto>
      <param><ptype>GLuint</ptype> <name>opcode</name></param>
      <param class="program"><ptype>GLuint</ptype> <name>program</name></param>
      <param><ptype>GLint</ptype> <name>location</name></param>
      <param><ptype>GLsizei</ptype> <name>bufSize</name></param>
      <param><ptype>GLsizei</ptype> *<name>written</name></param>
      <param>void *<name>params</name></param>
    </command>
    <!-- gl(Multi)Draw*Indirect(Count) with the commands in the bound DRAW_INDIRECT_BUFFER:
         `indirect` is that offset; `drawcount` a count, or for the *Count commands an
         offset into the bound PARAMETER_BUFFER. -->
    <command>
      <proto>void <name>glsDrawIndirect</name></proto>
      <param><ptype>GLuint</ptype> <name>opcode</name></param>
      <param group="PrimitiveType"><ptype>GLenum</ptype> <name>mode</name></param>
      <param group="DrawElementsType"><ptype>GLenum</ptype> <name>type</name></param>
      <param><ptype>GLuint64</ptype> <name>indirect</name></param>
      <param><ptype>GLint64</ptype> <name>drawcount</name></param>
      <param><ptype>GLsizei</ptype> <name>maxdrawcount</name></param>
      <param><ptype>GLsizei</ptype> <name>stride</name></param>
    </command>
    <!-- A multi-draw the client resolved, made one multi-draw on the server so that
         gl_DrawID counts its draws: glMultiDrawElements(BaseVertex) (`opcode`: the core
         command), and the indirect draws whose commands the client read (from client
         memory, or from the buffer because client arrays are enabled). `commands`:
         `drawcount` commands of five GLuints, (count, instanceCount, first or firstIndex,
         baseVertex, baseInstance); for glMultiDrawElements(BaseVertex) `first` is the
         draw's pointer as a byte offset (glstream/multi_draw.h). `indices`: the client
         indices of every draw, the offsets counting in them; none (indexBytes 0): the
         offsets (firstIndex) count in the bound element buffer. The server draws the
         indirect ones from a scratch DRAW_INDIRECT_BUFFER. -->
    <command>
      <proto>void <name>glsMultiDraw</name></proto>
      <param><ptype>GLuint</ptype> <name>opcode</name></param>
      <param group="PrimitiveType"><ptype>GLenum</ptype> <name>mode</name></param>
      <param group="DrawElementsType"><ptype>GLenum</ptype> <name>type</name></param>
      <param><ptype>GLsizei</ptype> <name>drawcount</name></param>
      <param len="drawcount*5">const <ptype>GLuint</ptype> *<name>commands</name></param>
      <param><ptype>GLsizeiptr</ptype> <name>indexBytes</name></param>
      <param len="indexBytes">const void *<name>indices</name></param>
    </command>
    <!-- Readbacks into client memory (glReadPixels, glGetTexImage, glGetPolygonStipple,
         glGetPixelMap*, glGetCompressedTexImage, glGetMap*v, their robust glGetn* forms
         and the DSA glGetTexture(Sub)Image, glGetCompressed*Texture*Image): the client
         computes the size (asking the server's state where it decides it: level sizes,
         map sizes) and the record carries it; the server recomputes it from its own
         state and refuses a mismatch. Data travels in the normal layout (the server's
         pack state is the default); the client applies its pack state. `texture` names
         the texture of the DSA commands (0 otherwise), x..depth the region of
         glReadPixels and the sub-image commands; bufSize is the robust commands'
         (-1 otherwise). `written`: the bytes GL wrote, `bytes` or 0 (a robust call GL
         refused). glsPixelPackOffset carries the same call with a GL_PIXEL_PACK_BUFFER
         offset instead of data. -->
    <command>
      <proto>void <name>glsPixelReadback</name></proto>
      <param><ptype>GLuint</ptype> <name>opcode</name></param>
      <param class="texture"><ptype>GLuint</ptype> <name>texture</name></param>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLint</ptype> <name>level</name></param>
      <param><ptype>GLint</ptype> <name>x</name></param>
      <param><ptype>GLint</ptype> <name>y</name></param>
      <param><ptype>GLint</ptype> <name>z</name></param>
      <param><ptype>GLsizei</ptype> <name>width</name></param>
      <param><ptype>GLsizei</ptype> <name>height</name></param>
      <param><ptype>GLsizei</ptype> <name>depth</name></param>
      <param group="PixelFormat"><ptype>GLenum</ptype> <name>format</name></param>
      <param group="PixelType"><ptype>GLenum</ptype> <name>type</name></param>
      <param><ptype>GLsizei</ptype> <name>bufSize</name></param>
      <param><ptype>GLsizeiptr</ptype> <name>bytes</name></param>
      <param len="1"><ptype>GLsizeiptr</ptype> *<name>written</name></param>
      <param len="bytes">void *<name>pixels</name></param>
    </command>
    <!-- Feedback and selection (glFeedbackBuffer, glSelectBuffer, glRenderMode): the
         client keeps the application's buffer; the server's GL writes into a buffer of
         the same size that the server's layer keeps (glsRenderBuffer sets it up), and
         leaving GL_FEEDBACK/GL_SELECT returns its contents (glsRenderMode: GL's return
         value, `written` values, in a reply of `bytes` = the buffer's bytes). -->
    <command>
      <proto>void <name>glsRenderBuffer</name></proto>
      <param><ptype>GLuint</ptype> <name>opcode</name></param>
      <param><ptype>GLsizei</ptype> <name>size</name></param>
      <param group="FeedbackType"><ptype>GLenum</ptype> <name>type</name></param>
    </command>
    <command>
      <proto><ptype>GLint</ptype> <name>glsRenderMode</name></proto>
      <param group="RenderingMode"><ptype>GLenum</ptype> <name>mode</name></param>
      <param><ptype>GLsizeiptr</ptype> <name>bytes</name></param>
      <param len="1"><ptype>GLint</ptype> *<name>written</name></param>
      <param len="bytes">void *<name>values</name></param>
    </command>
    <!-- glObjectPtrLabel / glGetObjectPtrLabel: the only objects named by a pointer are
         syncs, whose pointers are the client's sync ids (§5a): they travel as GLsync. -->
    <command>
      <proto>void <name>glsObjectPtrLabel</name></proto>
      <param><ptype>GLsync</ptype> <name>sync</name></param>
      <param><ptype>GLsizei</ptype> <name>length</name></param>
      <param>const <ptype>GLchar</ptype> *<name>label</name></param>
    </command>
    <command>
      <proto>void <name>glsGetObjectPtrLabel</name></proto>
      <param><ptype>GLsync</ptype> <name>sync</name></param>
      <param><ptype>GLsizei</ptype> <name>bufSize</name></param>
      <param len="1"><ptype>GLsizei</ptype> *<name>length</name></param>
      <param len="bufSize"><ptype>GLchar</ptype> *<name>label</name></param>
    </command>
    <!-- A linked program's interface, for the send SPU's program cache
         (spu/send/program_cache.cpp): the server serializes what the program queries
         answer (packer/include/glstream/program_interface.h: link status, info log,
         active attributes, uniforms and uniform blocks with their locations) into
         `data`; `written` is the serialization's size, also when it exceeds `bufSize`
         (nothing is written then: the client asks again with that size). `stages`: the
         GL_*_SHADER_BIT stages the client saw the last link link (0: not known); the
         server asks the pnames of those stages only (GL refuses them for others). -->
    <command>
      <proto>void <name>glsGetProgramInterface</name></proto>
      <param class="program"><ptype>GLuint</ptype> <name>program</name></param>
      <param><ptype>GLbitfield</ptype> <name>stages</name></param>
      <param><ptype>GLsizei</ptype> <name>bufSize</name></param>
      <param len="1"><ptype>GLsizei</ptype> *<name>written</name></param>
      <param len="bufSize">void *<name>data</name></param>
    </command>
    <!-- The format facts of one texture level image, renderbuffer or the default
         framebuffer, for the send SPU's format cache (spu/send/format_cache.cpp): the
         server asks its GL every pname whose value the driver's choice of a format decides
         (packer/include/glstream/format_facts.h) of the object the application asked about
         (`kind` GL_TEXTURE: level `level` of `texture`, or of the texture bound to `target`
         where `texture` is 0; GL_RENDERBUFFER: `renderbuffer`, or the bound one where 0;
         GL_FRAMEBUFFER: the bound draw framebuffer, the default one) and serializes the
         answers into `data`; `written` is their size, also when it exceeds `bufSize`. -->
    <command>
      <proto>void <name>glsGetFormatFacts</name></proto>
      <param><ptype>GLenum</ptype> <name>kind</name></param>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param class="texture"><ptype>GLuint</ptype> <name>texture</name></param>
      <param class="renderbuffer"><ptype>GLuint</ptype> <name>renderbuffer</name></param>
      <param><ptype>GLint</ptype> <name>level</name></param>
      <param><ptype>GLsizei</ptype> <name>bufSize</name></param>
      <param len="1"><ptype>GLsizei</ptype> *<name>written</name></param>
      <param len="bufSize">void *<name>data</name></param>
    </command>
  </commands>
</registry>
