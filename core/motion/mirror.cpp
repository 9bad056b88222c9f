#include "core/motion/mirror.h"

#include <array>
#include <cctype>
#include <limits>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"

namespace motionstyle {
namespace {

// The world mirror: x -> -x.
const Vec3 kWorldReflection{-1, 1, 1};

// The four diagonal reflections (determinant -1).
const std::array<Vec3, 4> kReflections = {Vec3{-1, 1, 1}, Vec3{1, -1, 1}, Vec3{1, 1, -1},
                                          Vec3{-1, -1, -1}};

Vec3 reflect(const Vec3& d, const Vec3& v) { return {d.x * v.x, d.y * v.y, d.z * v.z}; }

// d_left * m * d_right for diagonal d's.
Mat3 reflect(const Vec3& d_left, const Mat3& m, const Vec3& d_right) {
  const double l[3] = {d_left.x, d_left.y, d_left.z};
  const double r[3] = {d_right.x, d_right.y, d_right.z};
  Mat3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = l[i] * m(i, j) * r[j];
  return out;
}

double frobenius_distance(const Mat3& a, const Mat3& b) {
  double d = 0;
  for (int i = 0; i < 9; ++i) d += (a.m[i] - b.m[i]) * (a.m[i] - b.m[i]);
  return d;
}

// How far `d` is from carrying the children of `joint` onto those of its partner (cm).
double offset_mismatch(const Skeleton& skeleton, const std::vector<int>& partner, int joint,
                       const Vec3& d) {
  double error = 0;
  for (int child : skeleton.children(joint)) {
    error += length(reflect(d, skeleton.joint(child).offset) -
                    skeleton.joint(partner[child]).offset);
  }
  const auto& own_end = skeleton.joint(joint).end_site;
  const auto& partner_end = skeleton.joint(partner[joint]).end_site;
  if (own_end && partner_end) error += length(reflect(d, *own_end) - *partner_end);
  return error;
}

}  // namespace

std::string mirrored_joint_name(const std::string& name) {
  static const std::array<std::pair<const char*, const char*>, 14> kSwaps = {{
      {"_L", "_R"}, {"_R", "_L"}, {"Left", "Right"}, {"Right", "Left"}, {"left", "right"},
      {"right", "left"}, {".L", ".R"}, {".R", ".L"}, {".l", ".r"}, {".r", ".l"},
      {"_l", "_r"}, {"_r", "_l"}, {"L_", "R_"}, {"R_", "L_"},
  }};
  for (const auto& [from, to] : kSwaps) {
    const std::string f(from);
    const bool is_prefix = f.back() == '_';                  // "L_knee"
    const bool is_side_letter = !is_prefix && f.size() == 2;  // "Foot_L", "hand.l"
    for (size_t at = name.find(f); at != std::string::npos; at = name.find(f, at + 1)) {
      if (is_prefix && at != 0) continue;
      // A side letter must end the name or a word: "joint_Root" is not a right joint.
      const size_t after = at + f.size();
      if (is_side_letter && after < name.size() && std::isalnum(static_cast<unsigned char>(name[after]))) {
        continue;
      }
      std::string swapped = name;
      swapped.replace(at, f.size(), to);
      return swapped;
    }
  }
  return name;
}

MirrorPlan plan_mirror(const Skeleton& skeleton, const PoseSequence& poses) {
  const int n = skeleton.joint_count();
  MirrorPlan plan;
  plan.partner.resize(n);
  for (int j = 0; j < n; ++j) {
    const int other = skeleton.find(mirrored_joint_name(skeleton.joint(j).name));
    plan.partner[j] = other >= 0 ? other : j;
  }
  // A pair only mirrors if the partners' parents are partners too; otherwise treat both as
  // centre joints.
  for (int j = 0; j < n; ++j) {
    const int p = skeleton.joint(j).parent;
    const int q = skeleton.joint(plan.partner[j]).parent;
    const bool parents_pair = (p < 0 && q < 0) || (p >= 0 && q >= 0 && plan.partner[p] == q);
    if (!parents_pair || plan.partner[plan.partner[j]] != j) plan.partner[j] = j;
  }

  const GlobalPoses global = forward_kinematics(skeleton, poses);
  plan.reflection.assign(n, kWorldReflection);
  for (int j = 0; j < n; ++j) {
    const int k = plan.partner[j];
    if (k < j) {
      plan.reflection[j] = plan.reflection[k];  // Partners share one reflection.
      continue;
    }
    double best_offset = std::numeric_limits<double>::max();
    for (const Vec3& d : kReflections) {
      best_offset = std::min(best_offset, offset_mismatch(skeleton, plan.partner, j, d) +
                                              offset_mismatch(skeleton, plan.partner, k, d));
    }
    double best_score = std::numeric_limits<double>::max();
    for (const Vec3& d : kReflections) {
      const double offsets = offset_mismatch(skeleton, plan.partner, j, d) +
                             offset_mismatch(skeleton, plan.partner, k, d);
      if (offsets > best_offset + 0.5) continue;  // Within half a centimetre of the best fit.
      double score = 0;
      for (int f = 0; f < global.frames; ++f) {
        const Mat3 gj = matrix_from_quat(global.rotation(f, j));
        const Mat3 gk = matrix_from_quat(global.rotation(f, k));
        // Both directions, so that the choice is the same for the mirrored clip and mirroring
        // twice gives back the input.
        score += frobenius_distance(reflect(kWorldReflection, gj, d), gk) +
                 frobenius_distance(reflect(kWorldReflection, gk, d), gj);
      }
      if (score < best_score) {
        best_score = score;
        plan.reflection[j] = d;
      }
    }
  }
  return plan;
}

PoseSequence mirror(const Skeleton& skeleton, const PoseSequence& poses, const MirrorPlan& plan) {
  PoseSequence out = poses;
  for (int f = 0; f < poses.frames; ++f) {
    for (int j = 0; j < poses.joints; ++j) {
      const int parent = skeleton.joint(j).parent;
      const Vec3& parent_reflection = parent < 0 ? kWorldReflection : plan.reflection[parent];
      const int target = plan.partner[j];
      const Mat3 local = matrix_from_quat(poses.rotation(f, j));
      out.rotation(f, target) =
          quat_from_matrix(reflect(parent_reflection, local, plan.reflection[j]));
      out.translation(f, target) = reflect(parent_reflection, poses.translation(f, j));
    }
  }
  return out;
}

Clip mirror(const Clip& clip) {
  const PoseSequence poses = decode_poses(clip);
  const MirrorPlan plan = plan_mirror(*clip.skeleton, poses);
  return encode_poses(clip.skeleton, mirror(*clip.skeleton, poses, plan));
}

}  // namespace motionstyle
