#include "previs/core/fixture_model.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "previs/core/transform.hpp"

namespace previs {

ModelPose model_pose(const FixtureModel& model, const glm::vec3& pivot, const glm::vec3& mounting_deg, float pan_deg,
                     float tilt_deg) {
    ModelPose pose;
    pose.base = glm::translate(glm::translate(glm::mat4(1.0f), pivot) * glm::mat4(euler_rotation(mounting_deg)),
                               -model.pivot_in_base());
    pose.yoke = glm::rotate(pose.base * model.yoke_in_base, glm::radians(pan_deg), glm::vec3(0, 0, 1));
    pose.head = glm::rotate(pose.yoke * model.head_in_yoke, glm::radians(tilt_deg), glm::vec3(1, 0, 0));
    return pose;
}

}  // namespace previs
