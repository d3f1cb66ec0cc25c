#version 330 core
// Posed meshes at a pinhole camera's intrinsics. Positions are in the
// object's frame; u_camera_from_object maps them into the OpenCV camera
// frame (x right, y down, z forward, metres); u_clip_from_camera is the
// projection built from fx, fy, cx, cy (gcasp/render/projection.h).

layout(location = 0) in vec3 a_position;       // object frame
layout(location = 1) in vec3 a_face_normal;    // object frame, as oriented in the mesh
layout(location = 2) in vec3 a_vertex_normal;  // object frame, smoothed within a crease angle
layout(location = 3) in vec3 a_color;          // RGB in [0, 1]

uniform mat4 u_camera_from_object;
uniform mat3 u_rotation;  // rotation part of u_camera_from_object (normals)
uniform mat4 u_clip_from_camera;

out vec3 v_position_in_camera;
out vec3 v_face_normal_in_camera;
out vec3 v_vertex_normal_in_camera;
out vec3 v_color;

void main() {
  vec4 p = u_camera_from_object * vec4(a_position, 1.0);
  v_position_in_camera = p.xyz;
  v_face_normal_in_camera = u_rotation * a_face_normal;
  v_vertex_normal_in_camera = u_rotation * a_vertex_normal;
  v_color = a_color;
  gl_Position = u_clip_from_camera * p;
}
