/* cao_gl.h - the OpenGL 4.5 core functions curvao uses, loaded at run time.
 *
 * The library never links a GL implementation: functions come through the
 * loader the caller names (eglGetProcAddress, OSMesaGetProcAddress, ...), so
 * the same code runs on EGL (GPU or Mesa) and OSMesa. Code calls the usual
 * names (glBindTextureUnit, ...); the macros below route them through the
 * table. To use another function, add it to CAO_GL_FUNCTIONS and a #define.
 * Never include <GL/gl.h> in the same translation unit.
 */
#ifndef CURVAO_GL_H
#define CURVAO_GL_H

#include <GL/glcorearb.h>
#include <stdbool.h>

#define CAO_GL_FUNCTIONS(X)                                                    \
    X(PFNGLGETERRORPROC, GetError)                                             \
    X(PFNGLGETSTRINGPROC, GetString)                                           \
    X(PFNGLGETSTRINGIPROC, GetStringi)                                         \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                       \
    X(PFNGLENABLEPROC, Enable)                                                 \
    X(PFNGLDISABLEPROC, Disable)                                               \
    X(PFNGLISENABLEDPROC, IsEnabled)                                           \
    X(PFNGLVIEWPORTPROC, Viewport)                                             \
    X(PFNGLCLEARPROC, Clear)                                                   \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                         \
    X(PFNGLCLEARDEPTHPROC, ClearDepth)                                         \
    X(PFNGLCLEARNAMEDFRAMEBUFFERFVPROC, ClearNamedFramebufferfv)               \
    X(PFNGLFINISHPROC, Finish)                                                 \
    X(PFNGLFLUSHPROC, Flush)                                                   \
    X(PFNGLREADPIXELSPROC, ReadPixels)                                         \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                       \
    X(PFNGLDEPTHFUNCPROC, DepthFunc)                                           \
    X(PFNGLDEPTHRANGEFPROC, DepthRangef)                                       \
    X(PFNGLCLIPCONTROLPROC, ClipControl)                                       \
    X(PFNGLGETFLOATVPROC, GetFloatv)                                           \
    X(PFNGLDEPTHMASKPROC, DepthMask)                                           \
    X(PFNGLCOLORMASKPROC, ColorMask)                                           \
    X(PFNGLCOLORMASKIPROC, ColorMaski)                                         \
    X(PFNGLGETBOOLEANI_VPROC, GetBooleani_v)                                   \
    X(PFNGLPOLYGONMODEPROC, PolygonMode)                                       \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                         \
    X(PFNGLDRAWARRAYSPROC, DrawArrays)                                         \
    X(PFNGLDRAWARRAYSINSTANCEDPROC, DrawArraysInstanced)                       \
    X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                           \
    X(PFNGLDRAWELEMENTSPROC, DrawElements)                                     \
    X(PFNGLDEBUGMESSAGECALLBACKPROC, DebugMessageCallback)                     \
    X(PFNGLDEBUGMESSAGECONTROLPROC, DebugMessageControl)                       \
    X(PFNGLCREATESHADERPROC, CreateShader)                                     \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                     \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                   \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                       \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                             \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                     \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                   \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                     \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                       \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                     \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                           \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                   \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                         \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                         \
    X(PFNGLPROGRAMUNIFORM1IPROC, ProgramUniform1i)                             \
    X(PFNGLPROGRAMUNIFORM1FPROC, ProgramUniform1f)                             \
    X(PFNGLPROGRAMUNIFORM2IPROC, ProgramUniform2i)                             \
    X(PFNGLPROGRAMUNIFORM2FPROC, ProgramUniform2f)                             \
    X(PFNGLPROGRAMUNIFORM3FVPROC, ProgramUniform3fv)                           \
    X(PFNGLPROGRAMUNIFORM4FVPROC, ProgramUniform4fv)                           \
    X(PFNGLPROGRAMUNIFORMMATRIX4FVPROC, ProgramUniformMatrix4fv)               \
    X(PFNGLCREATETEXTURESPROC, CreateTextures)                                 \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                 \
    X(PFNGLBINDTEXTUREUNITPROC, BindTextureUnit)                               \
    X(PFNGLTEXTURESTORAGE2DPROC, TextureStorage2D)                             \
    X(PFNGLTEXTURESUBIMAGE2DPROC, TextureSubImage2D)                           \
    X(PFNGLTEXTUREPARAMETERIPROC, TextureParameteri)                           \
    X(PFNGLGETTEXTUREIMAGEPROC, GetTextureImage)                               \
    X(PFNGLGETTEXTURELEVELPARAMETERIVPROC, GetTextureLevelParameteriv)         \
    X(PFNGLGETTEXTUREPARAMETERIVPROC, GetTextureParameteriv)                   \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                   \
    X(PFNGLCREATESAMPLERSPROC, CreateSamplers)                                 \
    X(PFNGLDELETESAMPLERSPROC, DeleteSamplers)                                 \
    X(PFNGLBINDSAMPLERPROC, BindSampler)                                       \
    X(PFNGLSAMPLERPARAMETERIPROC, SamplerParameteri)                           \
    X(PFNGLCREATEFRAMEBUFFERSPROC, CreateFramebuffers)                         \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                         \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                               \
    X(PFNGLNAMEDFRAMEBUFFERTEXTUREPROC, NamedFramebufferTexture)               \
    X(PFNGLNAMEDFRAMEBUFFERDRAWBUFFERSPROC, NamedFramebufferDrawBuffers)       \
    X(PFNGLNAMEDFRAMEBUFFERREADBUFFERPROC, NamedFramebufferReadBuffer)         \
    X(PFNGLCHECKNAMEDFRAMEBUFFERSTATUSPROC, CheckNamedFramebufferStatus)       \
    X(PFNGLCREATEVERTEXARRAYSPROC, CreateVertexArrays)                         \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                         \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                               \
    X(PFNGLCREATEBUFFERSPROC, CreateBuffers)                                   \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                   \
    X(PFNGLNAMEDBUFFERSTORAGEPROC, NamedBufferStorage)                         \
    X(PFNGLVERTEXARRAYVERTEXBUFFERPROC, VertexArrayVertexBuffer)               \
    X(PFNGLVERTEXARRAYELEMENTBUFFERPROC, VertexArrayElementBuffer)             \
    X(PFNGLENABLEVERTEXARRAYATTRIBPROC, EnableVertexArrayAttrib)               \
    X(PFNGLVERTEXARRAYATTRIBFORMATPROC, VertexArrayAttribFormat)               \
    X(PFNGLVERTEXARRAYATTRIBBINDINGPROC, VertexArrayAttribBinding)             \
    X(PFNGLCREATEQUERIESPROC, CreateQueries)                                   \
    X(PFNGLDELETEQUERIESPROC, DeleteQueries)                                   \
    X(PFNGLBEGINQUERYPROC, BeginQuery)                                         \
    X(PFNGLENDQUERYPROC, EndQuery)                                             \
    X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)                       \
    X(PFNGLGETTEXTURESUBIMAGEPROC, GetTextureSubImage)                         \
    X(PFNGLISTEXTUREPROC, IsTexture)

typedef struct cao__gl_table {
#define CAO__GL_MEMBER(type, name) type name;
    CAO_GL_FUNCTIONS(CAO__GL_MEMBER)
#undef CAO__GL_MEMBER
    bool loaded;
} cao__gl_table;

extern cao__gl_table cao__gl;

/* Loads every function; on failure returns false and names the first
 * missing one in missing (may be NULL). Idempotent for the same loader. */
bool cao__gl_load(void *(*get_proc)(const char *name), const char **missing);

#define glGetError cao__gl.GetError
#define glGetString cao__gl.GetString
#define glGetStringi cao__gl.GetStringi
#define glGetIntegerv cao__gl.GetIntegerv
#define glEnable cao__gl.Enable
#define glDisable cao__gl.Disable
#define glIsEnabled cao__gl.IsEnabled
#define glViewport cao__gl.Viewport
#define glClear cao__gl.Clear
#define glClearColor cao__gl.ClearColor
#define glClearDepth cao__gl.ClearDepth
#define glClearNamedFramebufferfv cao__gl.ClearNamedFramebufferfv
#define glFinish cao__gl.Finish
#define glFlush cao__gl.Flush
#define glReadPixels cao__gl.ReadPixels
#define glPixelStorei cao__gl.PixelStorei
#define glDepthFunc cao__gl.DepthFunc
#define glDepthRangef cao__gl.DepthRangef
#define glClipControl cao__gl.ClipControl
#define glGetFloatv cao__gl.GetFloatv
#define glDepthMask cao__gl.DepthMask
#define glColorMask cao__gl.ColorMask
#define glColorMaski cao__gl.ColorMaski
#define glGetBooleani_v cao__gl.GetBooleani_v
#define glPolygonMode cao__gl.PolygonMode
#define glBindBuffer cao__gl.BindBuffer
#define glDrawArrays cao__gl.DrawArrays
#define glDrawArraysInstanced cao__gl.DrawArraysInstanced
#define glBlendFuncSeparate cao__gl.BlendFuncSeparate
#define glDrawElements cao__gl.DrawElements
#define glDebugMessageCallback cao__gl.DebugMessageCallback
#define glDebugMessageControl cao__gl.DebugMessageControl
#define glCreateShader cao__gl.CreateShader
#define glShaderSource cao__gl.ShaderSource
#define glCompileShader cao__gl.CompileShader
#define glGetShaderiv cao__gl.GetShaderiv
#define glGetShaderInfoLog cao__gl.GetShaderInfoLog
#define glDeleteShader cao__gl.DeleteShader
#define glCreateProgram cao__gl.CreateProgram
#define glAttachShader cao__gl.AttachShader
#define glLinkProgram cao__gl.LinkProgram
#define glGetProgramiv cao__gl.GetProgramiv
#define glGetProgramInfoLog cao__gl.GetProgramInfoLog
#define glDeleteProgram cao__gl.DeleteProgram
#define glUseProgram cao__gl.UseProgram
#define glGetUniformLocation cao__gl.GetUniformLocation
#define glProgramUniform1i cao__gl.ProgramUniform1i
#define glProgramUniform1f cao__gl.ProgramUniform1f
#define glProgramUniform2i cao__gl.ProgramUniform2i
#define glProgramUniform2f cao__gl.ProgramUniform2f
#define glProgramUniform3fv cao__gl.ProgramUniform3fv
#define glProgramUniform4fv cao__gl.ProgramUniform4fv
#define glProgramUniformMatrix4fv cao__gl.ProgramUniformMatrix4fv
#define glCreateTextures cao__gl.CreateTextures
#define glDeleteTextures cao__gl.DeleteTextures
#define glBindTextureUnit cao__gl.BindTextureUnit
#define glTextureStorage2D cao__gl.TextureStorage2D
#define glTextureSubImage2D cao__gl.TextureSubImage2D
#define glTextureParameteri cao__gl.TextureParameteri
#define glGetTextureImage cao__gl.GetTextureImage
#define glGetTextureLevelParameteriv cao__gl.GetTextureLevelParameteriv
#define glGetTextureParameteriv cao__gl.GetTextureParameteriv
#define glActiveTexture cao__gl.ActiveTexture
#define glCreateSamplers cao__gl.CreateSamplers
#define glDeleteSamplers cao__gl.DeleteSamplers
#define glBindSampler cao__gl.BindSampler
#define glSamplerParameteri cao__gl.SamplerParameteri
#define glCreateFramebuffers cao__gl.CreateFramebuffers
#define glDeleteFramebuffers cao__gl.DeleteFramebuffers
#define glBindFramebuffer cao__gl.BindFramebuffer
#define glNamedFramebufferTexture cao__gl.NamedFramebufferTexture
#define glNamedFramebufferDrawBuffers cao__gl.NamedFramebufferDrawBuffers
#define glNamedFramebufferReadBuffer cao__gl.NamedFramebufferReadBuffer
#define glCheckNamedFramebufferStatus cao__gl.CheckNamedFramebufferStatus
#define glCreateVertexArrays cao__gl.CreateVertexArrays
#define glDeleteVertexArrays cao__gl.DeleteVertexArrays
#define glBindVertexArray cao__gl.BindVertexArray
#define glCreateBuffers cao__gl.CreateBuffers
#define glDeleteBuffers cao__gl.DeleteBuffers
#define glNamedBufferStorage cao__gl.NamedBufferStorage
#define glVertexArrayVertexBuffer cao__gl.VertexArrayVertexBuffer
#define glVertexArrayElementBuffer cao__gl.VertexArrayElementBuffer
#define glEnableVertexArrayAttrib cao__gl.EnableVertexArrayAttrib
#define glVertexArrayAttribFormat cao__gl.VertexArrayAttribFormat
#define glVertexArrayAttribBinding cao__gl.VertexArrayAttribBinding
#define glCreateQueries cao__gl.CreateQueries
#define glDeleteQueries cao__gl.DeleteQueries
#define glBeginQuery cao__gl.BeginQuery
#define glEndQuery cao__gl.EndQuery
#define glGetQueryObjectui64v cao__gl.GetQueryObjectui64v
#define glGetTextureSubImage cao__gl.GetTextureSubImage
#define glIsTexture cao__gl.IsTexture

#endif
