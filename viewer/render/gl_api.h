#pragma once
// The viewer's OpenGL entry points, resolved at run time through the platform's
// GetProcAddress (GLFW's for the window, OSMesa's for headless rendering), so no binary links
// libGL. Every `glFoo` name below expands to a call through the table; the Dear ImGui OpenGL3
// backend is compiled with this header force-included (IMGUI_IMPL_OPENGL_LOADER_CUSTOM).
// Only viewer/render and the backend include it.

#include <GL/glcorearb.h>

#include <string>

namespace tdbn::gl {

struct Api {
#define X(name, type, required) type name = nullptr;
#include "gl_functions.inc"
#undef X
};

extern Api api;

// Looks up a GL function by name; null when unknown.
using ProcLookup = void* (*)(const char* name);

// Fills `api`; returns the names of required functions that could not be found (empty: ok).
std::string gl_load(ProcLookup lookup);

}  // namespace tdbn::gl

// glFoo -> tdbn::gl::api.Foo
#define glActiveTexture ::tdbn::gl::api.ActiveTexture
#define glAttachShader ::tdbn::gl::api.AttachShader
#define glBindBuffer ::tdbn::gl::api.BindBuffer
#define glBindSampler ::tdbn::gl::api.BindSampler
#define glBindTexture ::tdbn::gl::api.BindTexture
#define glBindVertexArray ::tdbn::gl::api.BindVertexArray
#define glBlendEquation ::tdbn::gl::api.BlendEquation
#define glBlendEquationSeparate ::tdbn::gl::api.BlendEquationSeparate
#define glBlendFunc ::tdbn::gl::api.BlendFunc
#define glBlendFuncSeparate ::tdbn::gl::api.BlendFuncSeparate
#define glBufferData ::tdbn::gl::api.BufferData
#define glBufferSubData ::tdbn::gl::api.BufferSubData
#define glClear ::tdbn::gl::api.Clear
#define glClearColor ::tdbn::gl::api.ClearColor
#define glClipControl ::tdbn::gl::api.ClipControl
#define glCompileShader ::tdbn::gl::api.CompileShader
#define glCreateProgram ::tdbn::gl::api.CreateProgram
#define glCreateShader ::tdbn::gl::api.CreateShader
#define glCullFace ::tdbn::gl::api.CullFace
#define glDeleteBuffers ::tdbn::gl::api.DeleteBuffers
#define glDeleteProgram ::tdbn::gl::api.DeleteProgram
#define glDeleteShader ::tdbn::gl::api.DeleteShader
#define glDeleteTextures ::tdbn::gl::api.DeleteTextures
#define glDeleteVertexArrays ::tdbn::gl::api.DeleteVertexArrays
#define glDepthFunc ::tdbn::gl::api.DepthFunc
#define glDepthMask ::tdbn::gl::api.DepthMask
#define glDetachShader ::tdbn::gl::api.DetachShader
#define glDisable ::tdbn::gl::api.Disable
#define glDrawArrays ::tdbn::gl::api.DrawArrays
#define glDrawElements ::tdbn::gl::api.DrawElements
#define glDrawElementsBaseVertex ::tdbn::gl::api.DrawElementsBaseVertex
#define glEnable ::tdbn::gl::api.Enable
#define glEnableVertexAttribArray ::tdbn::gl::api.EnableVertexAttribArray
#define glFinish ::tdbn::gl::api.Finish
#define glFlush ::tdbn::gl::api.Flush
#define glFrontFace ::tdbn::gl::api.FrontFace
#define glGenBuffers ::tdbn::gl::api.GenBuffers
#define glGenTextures ::tdbn::gl::api.GenTextures
#define glGenVertexArrays ::tdbn::gl::api.GenVertexArrays
#define glGetAttribLocation ::tdbn::gl::api.GetAttribLocation
#define glGetError ::tdbn::gl::api.GetError
#define glGetIntegerv ::tdbn::gl::api.GetIntegerv
#define glGetProgramInfoLog ::tdbn::gl::api.GetProgramInfoLog
#define glGetProgramiv ::tdbn::gl::api.GetProgramiv
#define glGetShaderInfoLog ::tdbn::gl::api.GetShaderInfoLog
#define glGetShaderiv ::tdbn::gl::api.GetShaderiv
#define glGetString ::tdbn::gl::api.GetString
#define glGetStringi ::tdbn::gl::api.GetStringi
#define glGetUniformLocation ::tdbn::gl::api.GetUniformLocation
#define glIsEnabled ::tdbn::gl::api.IsEnabled
#define glLinkProgram ::tdbn::gl::api.LinkProgram
#define glPixelStorei ::tdbn::gl::api.PixelStorei
#define glPolygonMode ::tdbn::gl::api.PolygonMode
#define glReadPixels ::tdbn::gl::api.ReadPixels
#define glScissor ::tdbn::gl::api.Scissor
#define glShaderSource ::tdbn::gl::api.ShaderSource
#define glTexImage2D ::tdbn::gl::api.TexImage2D
#define glTexParameteri ::tdbn::gl::api.TexParameteri
#define glUniform1f ::tdbn::gl::api.Uniform1f
#define glUniform1i ::tdbn::gl::api.Uniform1i
#define glUniform2fv ::tdbn::gl::api.Uniform2fv
#define glUniform3f ::tdbn::gl::api.Uniform3f
#define glUniform3fv ::tdbn::gl::api.Uniform3fv
#define glUniform4fv ::tdbn::gl::api.Uniform4fv
#define glUniformMatrix4fv ::tdbn::gl::api.UniformMatrix4fv
#define glUseProgram ::tdbn::gl::api.UseProgram
#define glVertexAttribPointer ::tdbn::gl::api.VertexAttribPointer
#define glViewport ::tdbn::gl::api.Viewport
