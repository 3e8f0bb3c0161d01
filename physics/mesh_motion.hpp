#pragma once
// Rigid motion of a mesh wall: at rest until `start`, then a rotation at `omega` (rad/s, right
// hand about the unit `axis` through `centre`) together with a translation at `velocity` (m/s):
//   tau = max(0, t - start),  R(t) = rotation by omega tau about axis,  d(t) = velocity tau
//   lab point of a body point p:   x = R (p - centre) + centre + d
//   body point of a lab point x:   p = R^T (x - centre - d) + centre
//   surface velocity at lab x:     u = velocity + omega axis x (x - centre - d)   (0 before start)
// The mesh is kept in its body frame (its vertices as read), so contacts are found against
// fixed triangles and only the sphere centre is moved into that frame (physics/mesh_wall_forces.hpp).
// Units: SI.
#include "core/vec3.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace wetdem::physics {

struct MeshMotion {
    Vec3 centre = Vec3::Zero();   ///< a point of the rotation axis, m
    Vec3 axis = Vec3::UnitY();    ///< unit
    double omega = 0.0;           ///< rad/s
    Vec3 velocity = Vec3::Zero(); ///< m/s
    double start = 0.0;           ///< time the motion starts, s
};

/// Where the mesh is at one time.
struct MeshPose {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Vec3 centre = Vec3::Zero();        ///< the axis point, in the lab (moved by d), m
    Vec3 body_centre = Vec3::Zero();   ///< the axis point in the body frame, m
    Vec3 angular_velocity = Vec3::Zero();
    Vec3 velocity = Vec3::Zero();
    double angle = 0.0;                ///< turned so far, rad
    double shift = 0.0;                ///< |d|, m

    [[nodiscard]] Vec3 to_body(const Vec3& x) const { return rotation.transpose() * (x - centre) + body_centre; }
    [[nodiscard]] Vec3 to_lab(const Vec3& p) const { return rotation * (p - body_centre) + centre; }
    [[nodiscard]] Vec3 direction_to_lab(const Vec3& n) const { return rotation * n; }
    [[nodiscard]] Vec3 surface_velocity(const Vec3& x) const { return velocity + angular_velocity.cross(x - centre); }
};

[[nodiscard]] inline MeshPose mesh_pose(const MeshMotion& m, double t)
{
    const double tau = std::max(0.0, t - m.start);
    const bool moving = t >= m.start;
    MeshPose pose;
    pose.angle = m.omega * tau;
    pose.rotation = Eigen::AngleAxisd(pose.angle, m.axis).toRotationMatrix();
    pose.body_centre = m.centre;
    pose.centre = m.centre + tau * m.velocity;
    pose.shift = tau * m.velocity.norm();
    pose.angular_velocity = moving ? Vec3(m.omega * m.axis) : Vec3::Zero();
    pose.velocity = moving ? m.velocity : Vec3::Zero();
    return pose;
}

/// Bound on how far the body-frame image of a lab point within `reach` of a's axis point moves
/// from pose a to pose b of one motion: |p_b - p_a| <= |R_b - R_a| reach + |d_b - d_a| with
/// |R_b - R_a| = 2 sin(|dtheta| / 2) <= |dtheta| (one axis), m.
[[nodiscard]] inline double body_frame_drift(const MeshPose& a, const MeshPose& b, double reach)
{
    return std::abs(b.angle - a.angle) * reach + std::abs(b.shift - a.shift);
}

}  // namespace wetdem::physics
