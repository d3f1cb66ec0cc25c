#include "gcasp/render/renderer.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

// OSMesa exports every OpenGL entry point itself: prototypes, no loader.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>  // before glext.h: it defines the GL types glext.h uses

#include <GL/glext.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "gcasp/core/logging.h"
#include "gcasp/render/embedded_shaders.h"
#include "gcasp/render/projection.h"

namespace gcasp {
namespace {

// Interleaved vertex: position, face normal, shading normal, colour.
constexpr int kFloatsPerVertex = 12;

std::string GlErrorName(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "GL error " + std::to_string(error);
  }
}

// A GL error here is a bug (or an exhausted machine), not bad input.
void CheckGl(const char* where) {
  const GLenum error = glGetError();
  CHECK(error == GL_NO_ERROR) << "OpenGL error in " << where << ": " << GlErrorName(error);
}

GLuint CompileShader(GLenum type, const char* source, const char* name) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::max(length, 1), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw std::runtime_error(std::string("cannot compile shader ") + name + ": " + log);
  }
  return shader;
}

// Unit shading normals per face corner (3xF per corner k): the
// area-weighted normals of the faces around the corner's vertex that lie
// within kCreaseAngle of the face's own; sharper edges stay sharp (boxes),
// and faces of opposite orientation (inconsistently oriented meshes) do
// not cancel each other.
std::array<Eigen::Matrix3Xf, 3> CornerNormals(const TriangleMesh& mesh) {
  const double kCosCrease = std::cos(40.0 * M_PI / 180.0);
  const int nv = mesh.NumVertices(), nf = mesh.NumFaces();
  Eigen::Matrix3Xd area_normals(3, nf);
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
    area_normals.col(f) = (mesh.vertices.col(mesh.faces(1, f)) - a).cross(mesh.vertices.col(mesh.faces(2, f)) - a);
  }
  const Eigen::Matrix3Xd unit = mesh.FaceNormals();
  // Faces around each vertex (compressed rows).
  std::vector<int> start(nv + 1, 0), faces_of(3 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) ++start[mesh.faces(k, f) + 1];
  }
  for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) faces_of[fill[mesh.faces(k, f)]++] = f;
  }
  std::array<Eigen::Matrix3Xf, 3> corners;
  for (int k = 0; k < 3; ++k) corners[k].resize(3, nf);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces(k, f);
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for (int i = start[v]; i < start[v + 1]; ++i) {
        const int g = faces_of[i];
        if (unit.col(g).dot(unit.col(f)) >= kCosCrease) n += area_normals.col(g);
      }
      const double norm = n.norm();
      corners[k].col(f) = (norm > 0.0 ? Eigen::Vector3d(n / norm) : Eigen::Vector3d(unit.col(f))).cast<float>();
    }
  }
  return corners;
}

}  // namespace

void RenderOptions::Check() const {
  if (!(std::isfinite(near_m) && near_m > 0.0)) {
    throw std::invalid_argument("RenderOptions::near_m must be finite and > 0");
  }
  if (!(std::isfinite(far_m) && far_m > near_m)) {
    throw std::invalid_argument("RenderOptions::far_m must be finite and > near_m");
  }
  if (!light_direction_in_camera.allFinite() || light_direction_in_camera.norm() == 0.0) {
    throw std::invalid_argument("RenderOptions::light_direction_in_camera must be finite and non-zero");
  }
  if (!(ambient >= 0.0 && ambient <= 1.0)) {
    throw std::invalid_argument("RenderOptions::ambient must be in [0, 1]");
  }
}

struct Renderer::Impl {
  OSMesaContext context = nullptr;
  // OSMesa needs a default framebuffer to make the context current; all
  // drawing goes to the framebuffer object below.
  std::vector<unsigned char> default_buffer = std::vector<unsigned char>(4 * 4 * 4);

  GLuint program = 0;
  GLint u_camera_from_object = -1, u_rotation = -1, u_clip_from_camera = -1;
  GLint u_id = -1, u_light_direction = -1, u_ambient = -1;

  GLuint framebuffer = 0;
  GLuint color_buffer = 0, normal_depth_buffer = 0, id_buffer = 0, depth_buffer = 0;
  int width = 0, height = 0;

  struct Uploaded {
    GLuint vertex_array = 0;
    GLuint vertex_buffer = 0;
    GLsizei num_vertices = 0;
    Sim3d camera_from_mesh;
    int id = 0;
  };
  std::vector<Uploaded> objects;

  void MakeCurrent() {
    CHECK(OSMesaMakeCurrent(context, default_buffer.data(), GL_UNSIGNED_BYTE, 4, 4)) << "OSMesaMakeCurrent failed";
  }

  void DeleteObjects() {
    for (Uploaded& o : objects) {
      glDeleteBuffers(1, &o.vertex_buffer);
      glDeleteVertexArrays(1, &o.vertex_array);
    }
    objects.clear();
  }

  void DeleteFramebuffer() {
    if (framebuffer == 0) return;
    glDeleteFramebuffers(1, &framebuffer);
    const GLuint buffers[] = {color_buffer, normal_depth_buffer, id_buffer, depth_buffer};
    glDeleteRenderbuffers(4, buffers);
    framebuffer = 0;
    width = height = 0;
  }

  void EnsureFramebuffer(int w, int h) {
    if (framebuffer != 0 && w == width && h == height) return;
    DeleteFramebuffer();
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (w > max_size || h > max_size) {
      throw std::invalid_argument("image size " + std::to_string(w) + "x" + std::to_string(h) +
                                  " exceeds the renderer's maximum " + std::to_string(max_size));
    }
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    auto attach = [&](GLuint& buffer, GLenum format, GLenum attachment) {
      glGenRenderbuffers(1, &buffer);
      glBindRenderbuffer(GL_RENDERBUFFER, buffer);
      glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, buffer);
    };
    attach(color_buffer, GL_RGBA8, GL_COLOR_ATTACHMENT0);
    attach(normal_depth_buffer, GL_RGBA32F, GL_COLOR_ATTACHMENT1);
    attach(id_buffer, GL_R32I, GL_COLOR_ATTACHMENT2);
    attach(depth_buffer, GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    CHECK(status == GL_FRAMEBUFFER_COMPLETE) << "incomplete framebuffer: " << status;
    const GLenum draw_buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    glDrawBuffers(3, draw_buffers);
    CheckGl("framebuffer set-up");
    width = w;
    height = h;
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (impl_->context == nullptr) {
    throw std::runtime_error(
        "OSMesa: cannot create an OpenGL 3.3 core-profile context (is libosmesa6 with llvmpipe installed?)");
  }
  impl_->MakeCurrent();
  const GLuint vertex = CompileShader(GL_VERTEX_SHADER, shaders::kMeshVert, "mesh.vert");
  const GLuint fragment = CompileShader(GL_FRAGMENT_SHADER, shaders::kMeshFrag, "mesh.frag");
  GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::max(length, 1), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    throw std::runtime_error("cannot link the mesh shaders: " + log);
  }
  impl_->program = program;
  impl_->u_camera_from_object = glGetUniformLocation(program, "u_camera_from_object");
  impl_->u_rotation = glGetUniformLocation(program, "u_rotation");
  impl_->u_clip_from_camera = glGetUniformLocation(program, "u_clip_from_camera");
  impl_->u_id = glGetUniformLocation(program, "u_id");
  impl_->u_light_direction = glGetUniformLocation(program, "u_light_direction");
  impl_->u_ambient = glGetUniformLocation(program, "u_ambient");
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);  // meshes need not be consistently oriented
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);
  CheckGl("renderer set-up");
  VLOG(1) << "renderer: " << Describe();
}

Renderer::~Renderer() {
  if (impl_->context == nullptr) return;
  impl_->MakeCurrent();
  impl_->DeleteObjects();
  impl_->DeleteFramebuffer();
  if (impl_->program != 0) glDeleteProgram(impl_->program);
  OSMesaDestroyContext(impl_->context);
}

std::string Renderer::Describe() const {
  impl_->MakeCurrent();
  auto text = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s == nullptr ? std::string("?") : std::string(reinterpret_cast<const char*>(s));
  };
  return "OpenGL " + text(GL_VERSION) + " (" + text(GL_RENDERER) + ")";
}

void Renderer::SetScene(const std::vector<RenderObject>& objects) {
  for (size_t k = 0; k < objects.size(); ++k) {
    const RenderObject& o = objects[k];
    const std::string where = "render object " + std::to_string(k) + ": ";
    if (o.mesh.Empty()) throw std::invalid_argument(where + "mesh has no faces");
    try {
      o.mesh.Check();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + e.what());
    }
    if (o.id < 0) throw std::invalid_argument(where + "id must be >= 0");
    if (!o.color.allFinite()) throw std::invalid_argument(where + "colour must be finite");
  }
  impl_->MakeCurrent();
  impl_->DeleteObjects();
  std::vector<float> data;
  for (const RenderObject& o : objects) {
    const TriangleMesh& mesh = o.mesh;
    const Eigen::Matrix3Xd face_normals = mesh.FaceNormals();
    const std::array<Eigen::Matrix3Xf, 3> corner_normals = CornerNormals(mesh);
    const bool vertex_colors = mesh.vertex_colors.cols() == mesh.NumVertices();
    data.clear();
    data.reserve(static_cast<size_t>(mesh.NumFaces()) * 3 * kFloatsPerVertex);
    for (int f = 0; f < mesh.NumFaces(); ++f) {
      for (int k = 0; k < 3; ++k) {
        const int v = mesh.faces(k, f);
        for (int i = 0; i < 3; ++i) data.push_back(static_cast<float>(mesh.vertices(i, v)));
        for (int i = 0; i < 3; ++i) data.push_back(static_cast<float>(face_normals(i, f)));
        for (int i = 0; i < 3; ++i) data.push_back(corner_normals[k](i, f));
        for (int i = 0; i < 3; ++i) {
          data.push_back(vertex_colors ? mesh.vertex_colors(i, v) / 255.0f : static_cast<float>(o.color[i]));
        }
      }
    }
    Impl::Uploaded up;
    up.num_vertices = 3 * mesh.NumFaces();
    up.camera_from_mesh = o.camera_from_mesh;
    up.id = o.id;
    glGenVertexArrays(1, &up.vertex_array);
    glBindVertexArray(up.vertex_array);
    glGenBuffers(1, &up.vertex_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, up.vertex_buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    for (GLuint attribute = 0; attribute < 4; ++attribute) {
      glEnableVertexAttribArray(attribute);
      glVertexAttribPointer(attribute, 3, GL_FLOAT, GL_FALSE, kFloatsPerVertex * sizeof(float),
                            reinterpret_cast<const void*>(static_cast<uintptr_t>(3 * attribute * sizeof(float))));
    }
    glBindVertexArray(0);
    impl_->objects.push_back(up);
  }
  CheckGl("scene upload");
}

void Renderer::SetPose(size_t index, const Sim3d& camera_from_mesh) {
  CHECK_LT(index, impl_->objects.size());
  impl_->objects[index].camera_from_mesh = camera_from_mesh;
}

RenderedImages Renderer::Render(const Intrinsics& intrinsics, const RenderOptions& options) {
  intrinsics.Check();
  options.Check();
  Impl& im = *impl_;
  im.MakeCurrent();
  const int w = intrinsics.width, h = intrinsics.height;
  im.EnsureFramebuffer(w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, im.framebuffer);
  glViewport(0, 0, w, h);
  const GLfloat clear_color[] = {0, 0, 0, 0};
  const GLint clear_id[] = {-1, -1, -1, -1};
  glClearBufferfv(GL_COLOR, 0, clear_color);
  glClearBufferfv(GL_COLOR, 1, clear_color);
  glClearBufferiv(GL_COLOR, 2, clear_id);
  const GLfloat clear_depth = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &clear_depth);

  glUseProgram(im.program);
  const Eigen::Matrix4f clip_from_camera = ClipFromCamera(intrinsics, options.near_m, options.far_m).cast<float>();
  glUniformMatrix4fv(im.u_clip_from_camera, 1, GL_FALSE, clip_from_camera.data());
  const Eigen::Vector3f light = options.light_direction_in_camera.normalized().cast<float>();
  glUniform3fv(im.u_light_direction, 1, light.data());
  glUniform1f(im.u_ambient, static_cast<float>(options.ambient));
  for (const Impl::Uploaded& o : im.objects) {
    const Eigen::Matrix4f camera_from_object = o.camera_from_mesh.ToMatrix().cast<float>();
    const Eigen::Matrix3f rotation = o.camera_from_mesh.RotationMatrix().cast<float>();
    glUniformMatrix4fv(im.u_camera_from_object, 1, GL_FALSE, camera_from_object.data());  // column-major
    glUniformMatrix3fv(im.u_rotation, 1, GL_FALSE, rotation.data());
    glUniform1i(im.u_id, o.id);
    glBindVertexArray(o.vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, o.num_vertices);
  }
  glBindVertexArray(0);

  // Read back. Framebuffer row r is image row r (see projection.h).
  RenderedImages out;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  cv::Mat normal_depth(h, w, CV_32FC4);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, normal_depth.data);
  out.ids.create(h, w, CV_32SC1);
  glReadBuffer(GL_COLOR_ATTACHMENT2);
  glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_INT, out.ids.data);
  cv::Mat rgba;
  if (options.read_color) {
    rgba.create(h, w, CV_8UC4);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
  }
  CheckGl("render and read-back");
  out.depth_m.create(h, w, CV_32FC1);
  if (options.read_normals) {
    out.normals_in_camera.create(h, w, CV_32FC3);
    cv::Mat outputs[] = {out.normals_in_camera, out.depth_m};
    const int from_to[] = {0, 0, 1, 1, 2, 2, 3, 3};
    cv::mixChannels(&normal_depth, 1, outputs, 2, from_to, 4);
  } else {
    cv::extractChannel(normal_depth, out.depth_m, 3);
  }
  if (options.read_color) cv::cvtColor(rgba, out.color, cv::COLOR_RGBA2RGB);
  return out;
}

}  // namespace gcasp
