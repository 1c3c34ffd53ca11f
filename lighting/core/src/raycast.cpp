#include "previs/core/raycast.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "previs/core/units.hpp"

namespace previs {

Ray camera_ray(const Camera& camera, float aspect, glm::vec2 ndc) {
    const glm::vec3 forward = glm::normalize(camera.target - camera.position);
    const glm::mat4 view = camera_view(camera);
    // The view's rows are the camera's right and up axes in world space.
    const glm::vec3 right{view[0][0], view[1][0], view[2][0]};
    const glm::vec3 up{view[0][1], view[1][1], view[2][1]};
    const float t = std::tan(radians(camera.fov_deg) * 0.5f);
    return {camera.position, glm::normalize(forward + ndc.x * t * aspect * right + ndc.y * t * up)};
}

namespace {

// Möller-Trumbore, two-sided.
std::optional<float> ray_triangle(const Ray& r, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 e1 = b - a, e2 = c - a;
    const glm::vec3 p = glm::cross(r.direction, e2);
    const float det = glm::dot(e1, p);
    if (std::abs(det) < 1e-12f) return std::nullopt;
    const float inv = 1.0f / det;
    const glm::vec3 s = r.origin - a;
    const float u = glm::dot(s, p) * inv;
    if (u < 0.0f || u > 1.0f) return std::nullopt;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(r.direction, q) * inv;
    if (v < 0.0f || u + v > 1.0f) return std::nullopt;
    const float t = glm::dot(e2, q) * inv;
    if (t <= 0.0f) return std::nullopt;
    return t;
}

}  // namespace

std::optional<float> ray_sphere(const Ray& ray, const glm::vec3& centre, float radius) {
    const glm::vec3 oc = ray.origin - centre;
    const float b = glm::dot(oc, ray.direction);
    const float c = glm::dot(oc, oc) - radius * radius;
    const float disc = b * b - c;
    if (disc < 0.0f) return std::nullopt;
    const float t = -b - std::sqrt(disc);
    if (t > 0.0f) return t;
    const float t2 = -b + std::sqrt(disc);
    return t2 > 0.0f ? std::optional<float>(t2) : std::nullopt;
}

std::optional<RayHit> raycast(const Venue& venue, const Ray& ray) {
    std::optional<RayHit> best;
    for (std::size_t o = 0; o < venue.objects.size(); ++o) {
        const VenueObject& object = venue.objects[o];
        const Mesh& mesh = venue.meshes[object.mesh];
        // Test in the object's space; distances stay comparable because the direction is
        // mapped too and t is shared between the two spaces.
        const glm::mat4 inverse = glm::inverse(object.model);
        const Ray local{glm::vec3(inverse * glm::vec4(ray.origin, 1.0f)),
                        glm::vec3(inverse * glm::vec4(ray.direction, 0.0f))};
        for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
            const auto t =
                ray_triangle(local, mesh.vertices[mesh.indices[i]].position,
                             mesh.vertices[mesh.indices[i + 1]].position, mesh.vertices[mesh.indices[i + 2]].position);
            if (t && (!best || *t < best->distance)) best = RayHit{*t, ray.origin + *t * ray.direction, o};
        }
    }
    return best;
}

}  // namespace previs
