#include "render/gl/shader.h"

#include <stdexcept>
#include <vector>

namespace rotorlab {
namespace {

std::string info_log(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program) {
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  } else {
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  }
  std::vector<char> log(static_cast<size_t>(length > 1 ? length : 1), '\0');
  if (is_program) {
    glGetProgramInfoLog(object, length, nullptr, log.data());
  } else {
    glGetShaderInfoLog(object, length, nullptr, log.data());
  }
  return log.data();
}

GLuint compile(GLenum stage, const char* source, const std::string& name) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = info_log(shader, false);
    glDeleteShader(shader);
    throw std::runtime_error("shader '" + name + "' (" + (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                             ") does not compile: " + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& vertex_source, const std::string& fragment_source,
                             const std::string& name) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source.c_str(), name);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source.c_str(), name);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    const std::string log = info_log(program_, true);
    glDeleteProgram(program_);
    throw std::runtime_error("shader '" + name + "' does not link: " + log);
  }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

GLint ShaderProgram::location(const char* uniform) {
  auto it = locations_.find(uniform);
  if (it == locations_.end()) it = locations_.emplace(uniform, glGetUniformLocation(program_, uniform)).first;
  return it->second;
}

void ShaderProgram::set(const char* uniform, const Eigen::Matrix4f& m) {
  glUniformMatrix4fv(location(uniform), 1, GL_FALSE, m.data());  // Eigen is column-major, as GL
}
void ShaderProgram::set(const char* uniform, const Eigen::Vector2f& v) { glUniform2fv(location(uniform), 1, v.data()); }
void ShaderProgram::set(const char* uniform, const Eigen::Vector3f& v) { glUniform3fv(location(uniform), 1, v.data()); }
void ShaderProgram::set(const char* uniform, const Eigen::Vector4f& v) { glUniform4fv(location(uniform), 1, v.data()); }
void ShaderProgram::set(const char* uniform, float v) { glUniform1f(location(uniform), v); }
void ShaderProgram::set(const char* uniform, int v) { glUniform1i(location(uniform), v); }

}  // namespace rotorlab
