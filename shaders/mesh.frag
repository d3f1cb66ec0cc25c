#version 330 core
// Writes, per pixel: shaded colour, the geometric normal with the metric
// depth (camera z, metres) and the object's id.

in vec3 v_position_in_camera;
in vec3 v_face_normal_in_camera;
in vec3 v_vertex_normal_in_camera;
in vec3 v_color;

uniform int u_id;
uniform vec3 u_light_direction;  // unit, towards the light, camera frame
uniform float u_ambient;         // share of light that is ambient, [0, 1]

layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_normal_depth;
layout(location = 2) out int out_id;

void main() {
  vec3 face_normal = normalize(v_face_normal_in_camera);
  vec3 shading_normal = normalize(v_vertex_normal_in_camera);
  // Shading normals are smoothed within a crease angle (renderer.cc), so
  // they agree with the face normal; guard against degenerate input.
  if (!(dot(shading_normal, face_normal) > 0.0)) shading_normal = face_normal;
  // Two-sided lighting: light the side that faces the camera.
  vec3 to_camera = -v_position_in_camera;
  if (dot(face_normal, to_camera) < 0.0) shading_normal = -shading_normal;
  float diffuse = max(dot(shading_normal, u_light_direction), 0.0);
  out_color = vec4(v_color * (u_ambient + (1.0 - u_ambient) * diffuse), 1.0);
  out_normal_depth = vec4(face_normal, v_position_in_camera.z);
  out_id = u_id;
}
