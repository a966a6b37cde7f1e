// Cube face matrices for scene captures (sky and dynamic reflection).
#include "gl_util.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace marea::gl::detail {

std::array<glm::mat4, 6> cube_face_views(const glm::vec3& c) {
  // GL cube map faces are addressed with the major axis and (sc, tc) per the
  // table of the GL 4.5 spec, sec. 8.13; these look-at frames reproduce it.
  return {glm::lookAt(c, c + glm::vec3(1, 0, 0), glm::vec3(0, -1, 0)),
          glm::lookAt(c, c + glm::vec3(-1, 0, 0), glm::vec3(0, -1, 0)),
          glm::lookAt(c, c + glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)),
          glm::lookAt(c, c + glm::vec3(0, -1, 0), glm::vec3(0, 0, -1)),
          glm::lookAt(c, c + glm::vec3(0, 0, 1), glm::vec3(0, -1, 0)),
          glm::lookAt(c, c + glm::vec3(0, 0, -1), glm::vec3(0, -1, 0))};
}

glm::mat4 cube_face_projection(float near_m, float far_m) {
  return glm::perspective(glm::radians(90.0f), 1.0f, near_m, far_m);
}

}  // namespace marea::gl::detail
