#pragma once
// ShaderProgram: a linked GLSL 3.30 core program (vertex + fragment), with uniform setters by name.
// Needs a current GL context; compile or link errors throw std::runtime_error with the GL info log.
#include <glad/gl.h>

#include <Eigen/Core>
#include <string>
#include <unordered_map>

namespace rotorlab {

class ShaderProgram {
 public:
  ShaderProgram(const std::string& vertex_source, const std::string& fragment_source, const std::string& name);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { glUseProgram(program_); }
  void set(const char* uniform, const Eigen::Matrix4f& m);
  void set(const char* uniform, const Eigen::Vector2f& v);
  void set(const char* uniform, const Eigen::Vector3f& v);
  void set(const char* uniform, const Eigen::Vector4f& v);
  void set(const char* uniform, float v);
  void set(const char* uniform, int v);

 private:
  GLint location(const char* uniform);
  GLuint program_ = 0;
  std::unordered_map<std::string, GLint> locations_;
};

}  // namespace rotorlab
