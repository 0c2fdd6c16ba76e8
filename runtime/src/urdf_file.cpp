// A serial chain out of a URDF file. urdfdom parses the model; tinyxml (which urdfdom reads
// with) gives the line of every element for messages, and the structural checks urdfdom does
// not make (a link with two parents, a cycle).
//
// For a moving joint k with origin O_k (parent link to joint frame) and unit axis a_k, URDF says
//   T_link_k = T_link_{k-1} F_k O_k Rot(a_k, q_k),
// F_k being the fixed joints between link k-1 and joint k's parent. With R_a a constant rotation
// taking z onto a_k, Rot(a_k, q) = R_a Rz(q) R_a^T (Trans likewise), so with G_k = F_k O_k
//   T_link_n = (G_1 R_a1) Mz(q_1) (R_a1^T G_2 R_a2) Mz(q_2) ... Mz(q_n) R_an^T,
// which is robot.hpp's  base * M_1 C_1 M_2 C_2 ... M_n C_n  with C_k = R_ak^T G_{k+1} R_a{k+1}
// and C_n = I: frame k is link k's URDF frame turned by X_k = R_ak C_k, and link k's inertial
// data is moved into it.
#include "dyngen/urdf_file.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>

#include "urdf_off_chain.hpp"
#include "urdf_xml.hpp"

namespace dyngen {
namespace {

using urdf_off_chain::movable_type;
using urdf_off_chain::number;

using Eigen::Matrix3d;
using Eigen::Vector3d;

struct Pose {
  Matrix3d R = Matrix3d::Identity();
  Vector3d p = Vector3d::Zero();
  Pose operator*(const Pose& o) const { return {R * o.R, R * o.p + p}; }
};

// URDF writers round pi/2 (UR5: 1.57079632679, 5e-12 rad off). Rotation entries within 1e-10
// of 0 or +-1, in a row and column that are otherwise such, are taken as exact, so that folding
// sees the 90-degree structure; the torques move by ~1e-11 relative.
Matrix3d snap(Matrix3d R) {
  constexpr double tol = 1e-10;
  auto near_unit = [&](double x) { return std::abs(std::abs(x) - 1) < tol; };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (!near_unit(R(i, j))) continue;
      bool axis = true;
      for (int k = 0; k < 3; ++k)
        if ((k != j && std::abs(R(i, k)) >= tol) || (k != i && std::abs(R(k, j)) >= tol)) axis = false;
      if (!axis) continue;
      const double sign = R(i, j) > 0 ? 1 : -1;
      for (int k = 0; k < 3; ++k) R(i, k) = R(k, j) = 0;
      R(i, j) = sign;
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::abs(R(i, j)) < 1e-15) R(i, j) = 0;  // rounding noise of cos(pi/2) in mixed rotations
  return R;
}

Pose to_pose(const urdf::Pose& u) {
  const urdf::Rotation& q = u.rotation;
  const Eigen::Quaterniond quat(q.w, q.x, q.y, q.z);
  return {snap(quat.normalized().toRotationMatrix()), Vector3d(u.position.x, u.position.y, u.position.z)};
}

/// A rotation taking z onto the unit vector a (Rodrigues about z x a): exact for axis-aligned a.
Matrix3d z_onto(const Vector3d& a) {
  const double s = std::hypot(a.x(), a.y());
  if (s == 0) return a.z() > 0 ? Matrix3d::Identity() : Matrix3d(Eigen::Vector3d(1, -1, -1).asDiagonal());
  const Vector3d k(-a.y() / s, a.x() / s, 0);
  Matrix3d K;
  K << 0, -k.z(), k.y(), k.z(), 0, -k.x(), -k.y(), k.x(), 0;
  return snap(a.z() * Matrix3d::Identity() + s * K + (1 - a.z()) * k * k.transpose());
}

std::string c_identifier(const std::string& name) {
  std::string out;
  for (char ch : name) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "robot_" + out;
  return out;
}

// console_bridge is where urdfdom reports what it rejects: keep it for our message.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

/// One rigid body of the chain: a moving link and everything fixed to it.
struct Body {
  std::string anchor;     // the link joint k moves
  bool has_inertial = false;
  std::vector<UrdfLumpedLink> links;  // the anchor, then every link lumped into it
  double mass = 0;
  Vector3d first_moment = Vector3d::Zero();  // sum of m c, in the anchor frame
  Matrix3d I_origin = Matrix3d::Zero();      // about the anchor origin, anchor axes
};

// A frame as URDF writes one: xyz and roll-pitch-yaw, R = Rz(yaw) Ry(pitch) Rx(roll).
void set_frame(std::array<double, 3>& xyz, std::array<double, 3>& rpy, const Pose& f) {
  const Matrix3d& R = f.R;
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  if (std::abs(R(2, 0)) < 1 - 1e-12) {
    rpy = {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
  } else {
    rpy = {0.0, pitch, std::atan2(-R(0, 1), R(1, 1))};  // gimbal lock: all of the rotation in yaw
  }
  for (double& v : rpy) v = std::abs(v) < 1e-15 ? 0.0 : v;
  xyz = {f.p.x(), f.p.y(), f.p.z()};
}

class Reader {
 public:
  Reader(std::string path, const UrdfOptions& urdf, const LoadOptions& options)
      : path_(std::move(path)), urdf_(urdf), options_(options) {}

  LoadResult read(const std::string& text);

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw RobotFileError(path_ + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what);
  }
  void warn(int line, const std::string& what) {
    if (options_.strict) fail(line, what + " (an error in strict mode)");
    warnings_.push_back(path_ + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what);
  }
  int line_of_joint(const std::string& name) const { return lines_.joint(name); }
  int line_of_link(const std::string& name) const { return lines_.link(name); }

  void parse(const std::string& text);
  void lock(const urdf::Joint& j, double value, const std::string& option);
  void off_chain(const urdf::Link& base, const urdf::Link& tip, const std::set<std::string>& on_chain);
  urdf::LinkConstSharedPtr find_link(const std::string& name, const char* option) const;
  bool moves(const urdf::Joint& j) const { return movable_type(j.type) && !locks_.count(j.name); }
  Vector3d unit_axis(const urdf::Joint& j) const;
  Pose joint_motion(const urdf::Joint& j, double q) const;
  void check_inertial(const urdf::Link& link);
  void add_inertial(Body& body, const urdf::Link& link, const Pose& T);

  std::string path_;
  const UrdfOptions& urdf_;
  const LoadOptions& options_;
  std::vector<std::string> warnings_;
  std::vector<std::string> notes_, ignored_;
  urdf_xml::Lines lines_;
  std::map<std::string, double> locks_;
  urdf::ModelInterfaceSharedPtr model_;
};

urdf::LinkConstSharedPtr Reader::find_link(const std::string& name, const char* option) const {
  urdf::LinkConstSharedPtr link = model_->getLink(name);
  if (!link) {
    std::string names;
    for (const auto& [n, l] : model_->links_) names += (names.empty() ? "" : ", ") + n;
    fail(0, std::string(option) + ": no link named '" + name + "' (the links are " + names + ")");
  }
  return link;
}

Vector3d Reader::unit_axis(const urdf::Joint& j) const {
  Vector3d a(j.axis.x, j.axis.y, j.axis.z);
  if (!a.allFinite() || a.norm() < 1e-12)
    fail(line_of_joint(j.name), "joint '" + j.name + "': axis (" + number(a.x()) + ", " + number(a.y()) + ", " +
                                    number(a.z()) + ") has no direction");
  a.normalize();
  for (double& v : a) v = std::abs(v) < 1e-12 ? 0.0 : v;  // rounding noise of an axis-aligned axis
  return a.normalized();
}

Pose Reader::joint_motion(const urdf::Joint& j, double q) const {
  if (!movable_type(j.type)) return {};
  const Vector3d a = unit_axis(j);
  if (j.type == urdf::Joint::PRISMATIC) return {Matrix3d::Identity(), q * a};
  return {Eigen::AngleAxisd(q, a).toRotationMatrix(), Vector3d::Zero()};
}

void Reader::check_inertial(const urdf::Link& link) {
  const urdf::Inertial& in = *link.inertial;
  const int line = lines_.inertial(link.name);
  const std::string where = "link '" + link.name + "': inertial: ";
  const std::array<double, 6> t{in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz};
  const std::array<double, 10> all{in.mass, t[0], t[1], t[2], t[3], t[4], t[5], in.origin.position.x,
                                   in.origin.position.y, in.origin.position.z};
  if (!std::all_of(all.begin(), all.end(), [](double v) { return std::isfinite(v); }))
    fail(line, where + "a number is not finite");
  if (in.mass < 0) fail(line, where + "mass " + number(in.mass) + " is negative");
  const InertiaProblems p = inertia_problems(t);
  if (!p.error.empty()) fail(line, where + p.error);
  if (!p.warning.empty()) warn(line, where + p.warning);
}

// Lumps a link's inertial data into its body; T is the link's frame in the body's anchor frame.
void Reader::add_inertial(Body& body, const urdf::Link& link, const Pose& T) {
  if (!link.inertial) return;
  check_inertial(link);
  body.has_inertial = true;
  const urdf::Inertial& in = *link.inertial;
  const Pose frame = T * to_pose(in.origin);  // the inertial frame: at the COM, axes of the tensor
  Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Vector3d& c = frame.p;
  body.mass += in.mass;
  body.first_moment += in.mass * c;
  body.I_origin += frame.R * I * frame.R.transpose() + in.mass * (c.dot(c) * Matrix3d::Identity() - c * c.transpose());
}

void Reader::parse(const std::string& text) {
  lines_ = urdf_xml::check(path_, text);
  // console_bridge's handler is process-wide: one parse at a time.
  static std::mutex parsing;
  const std::lock_guard<std::mutex> lock(parsing);
  CapturedLog log;
  model_ = urdf::parseURDF(text);
  // urdfdom logs some rejections (a mass of "1kg", an <inertia> without izz) and goes on with
  // zeros: any error it logs is ours too. Its messages name the element in brackets.
  if (!model_ || !log.errors.empty()) {
    std::string all;
    for (const std::string& e : log.errors) all += (all.empty() ? "" : "; ") + e;
    int line = 0;  // of the first joint or link named in brackets
    for (std::size_t open = all.find('['); open != std::string::npos && line == 0; open = all.find('[', open + 1)) {
      const std::size_t close = all.find(']', open + 1);
      if (close == std::string::npos) break;
      const std::string name = all.substr(open + 1, close - open - 1);
      line = line_of_joint(name) ? line_of_joint(name) : line_of_link(name);
    }
    fail(line, "not a valid URDF: " + (all.empty() ? std::string("urdfdom rejects it") : all));
  }
}

// Fixes a movable joint at `value`; a position outside its <limit> is a warning.
void Reader::lock(const urdf::Joint& j, double value, const std::string& option) {
  if (!std::isfinite(value)) fail(0, option + ": the position of joint '" + j.name + "' is not finite");
  unit_axis(j);
  if (!locks_.emplace(j.name, value).second) fail(0, option + ": joint '" + j.name + "' is locked twice");
  if (j.type != urdf::Joint::CONTINUOUS && j.limits && j.limits->lower < j.limits->upper &&
      (value < j.limits->lower || value > j.limits->upper))
    warn(line_of_joint(j.name), "joint '" + j.name + "': " + option + " position " + number(value) +
                                    " is outside its <limit> [" + number(j.limits->lower) + ", " +
                                    number(j.limits->upper) + "]");
}

// The joints off the chain: those on links fixed to the base are left out with a note; all the
// others are locked by --lock-rest, or reported in one error with the --lock list that fixes them.
void Reader::off_chain(const urdf::Link& base, const urdf::Link& tip, const std::set<std::string>& on_chain) {
  const urdf_off_chain::OffChain o = urdf_off_chain::classify(*model_, base, on_chain, locks_);
  const auto names = [](const std::vector<const urdf::Joint*>& joints) {
    std::string list;
    for (const urdf::Joint* j : joints) list += (list.empty() ? "" : ", ") + j->name;
    return list;
  };
  for (const urdf::Joint* j : o.ignored) ignored_.push_back(j->name);
  if (!o.ignored.empty())
    notes_.push_back(path_ + ": " + std::to_string(o.ignored.size()) + " joint(s) off the chain hang from links fixed to '" +
                     base.name + "' and cannot move its torques, ignored: " + names(o.ignored));
  if (!o.need_lock.empty() && urdf_.lock_rest) {
    for (const urdf::Joint* j : o.need_lock) lock(*j, *urdf_.lock_rest, "--lock-rest");
    notes_.push_back(path_ + ": --lock-rest fixed " + std::to_string(o.need_lock.size()) + " joint(s) at " +
                     number(*urdf_.lock_rest) + ": " + names(o.need_lock));
  }
  std::vector<std::string> problems;
  int line = 0;
  const auto first_line = [&](const std::vector<const urdf::Joint*>& joints) {
    if (!line && !joints.empty()) line = line_of_joint(joints.front()->name);
  };
  if (!o.need_lock.empty() && !urdf_.lock_rest) {
    first_line(o.need_lock);
    std::string paste;
    for (const urdf::Joint* j : o.need_lock) paste += " --lock " + j->name + "=" + number(urdf_off_chain::suggested_lock(*j));
    problems.push_back(std::to_string(o.need_lock.size()) + " joint(s) off the chain from '" + base.name + "' to '" +
                       tip.name + "' ride on its moving links and must be fixed: " + names(o.need_lock) +
                       "; add" + paste + " (positions inside each <limit>; or fix them all at one position with "
                       "--lock-rest VALUE), or choose another --base or --tip");
  }
  if (!o.unsupported.empty()) {
    first_line(o.unsupported);
    problems.push_back("joint(s) " + names(o.unsupported) +
                       " off the chain ride on its moving links and are neither revolute, continuous, prismatic "
                       "nor fixed, so they cannot be locked: choose another --base or --tip");
  }
  for (const urdf::Joint* j : o.mimic_on_chain) {
    first_line(o.mimic_on_chain);
    problems.push_back("joint '" + j->name + "' on the chain mimics joint '" + j->mimic->joint_name +
                       "': coupled joints are not supported; fix it with --lock " + j->name + "=" +
                       number(urdf_off_chain::suggested_lock(*j)));
  }
  if (problems.empty()) return;
  std::string all;
  for (const std::string& p : problems) all += (all.empty() ? "" : "; and ") + p;
  fail(line, all);
}

LoadResult Reader::read(const std::string& text) {
  parse(text);
  for (const auto& [name, value] : urdf_.locks) {
    const auto it = model_->joints_.find(name);
    if (it == model_->joints_.end()) fail(0, "--lock: no joint named '" + name + "'");
    if (!movable_type(it->second->type)) fail(line_of_joint(name), "--lock: joint '" + name + "' does not move");
    lock(*it->second, value, "--lock");
  }
  if (urdf_.lock_rest && !std::isfinite(*urdf_.lock_rest)) fail(0, "--lock-rest: the position is not finite");
  const urdf::LinkConstSharedPtr base = urdf_.base.empty() ? model_->getRoot() : find_link(urdf_.base, "--base");

  // The tips of the moving chains below the base.
  std::vector<std::string> tips;
  std::function<bool(const urdf::Link&)> scan = [&](const urdf::Link& link) {
    bool moving_below = false;
    for (const urdf::JointSharedPtr& j : link.child_joints) {
      const urdf::LinkConstSharedPtr child = model_->getLink(j->child_link_name);
      const bool below = scan(*child);
      if (moves(*j) && !below) tips.push_back(child->name);
      moving_below = moving_below || below || moves(*j);
    }
    return moving_below;
  };
  scan(*base);

  urdf::LinkConstSharedPtr tip;
  if (!urdf_.tip.empty()) {
    tip = find_link(urdf_.tip, "--tip");
  } else {
    if (tips.empty()) fail(0, "no moving joint below link '" + base->name + "'");
    if (tips.size() > 1) {
      std::sort(tips.begin(), tips.end());
      std::string list;
      for (const std::string& t : tips) list += (list.empty() ? "" : ", ") + t;
      fail(0, "the tree has several tips reached through moving joints (" + list +
                  "): choose one with --tip, and fix the joints to the others with --lock JOINT=POSITION");
    }
    tip = model_->getLink(tips.front());
  }
  if (tip == base) fail(0, "--tip: link '" + tip->name + "' is the base link: the chain has no joints");
  // The chain, as the set of its links, base excluded.
  std::set<std::string> on_chain;
  for (urdf::LinkConstSharedPtr l = tip; l != base; l = l->getParent()) {
    if (!l->getParent()) fail(0, "--tip: link '" + tip->name + "' is not below the base link '" + base->name + "'");
    const urdf::Joint& j = *l->parent_joint;
    if (!movable_type(j.type) && j.type != urdf::Joint::FIXED)
      fail(line_of_joint(j.name), "joint '" + j.name +
                                      "' on the chain: only revolute, continuous, prismatic and fixed joints are supported");
    on_chain.insert(l->name);
  }
  off_chain(*base, *tip, on_chain);

  // Walk the tree from the base: a moving joint on the chain starts the next body; anything else
  // is fixed to the body it hangs from, or, on the base's body, ignored (off_chain()).
  // T is the current link's frame in its body's anchor frame.
  LoadResult result;
  RobotDescription& robot = result.robot;
  std::vector<Body> bodies(1);  // bodies[0]: the base, which does not move
  std::vector<Pose> G(1);       // G[k]: joint k's frame in body k-1's anchor frame (G[0] unused)
  std::vector<const urdf::Joint*> joints(1, nullptr);
  std::function<void(const urdf::Link&, std::size_t, const Pose&)> walk = [&](const urdf::Link& link, std::size_t b,
                                                                              const Pose& T) {
    add_inertial(bodies[b], link, T);
    for (const urdf::JointSharedPtr& j : link.child_joints) {
      const urdf::Link& child = *model_->getLink(j->child_link_name);
      const Pose origin = T * to_pose(j->parent_to_joint_origin_transform);
      const auto lumped = [&](bool locked, double position) {
        const double mass = child.inertial ? child.inertial->mass : 0.0;
        return UrdfLumpedLink{child.name, j->name, locked, position, child.inertial != nullptr, mass};
      };
      if (moves(*j) && on_chain.count(child.name)) {
        bodies.emplace_back();
        bodies.back().anchor = child.name;
        bodies.back().links.push_back(lumped(false, 0));
        G.push_back(origin);
        joints.push_back(j.get());
        walk(child, bodies.size() - 1, Pose{});
      } else if (j->type == urdf::Joint::FIXED || locks_.count(j->name)) {
        const auto lock = locks_.find(j->name);
        const double q = lock == locks_.end() ? 0.0 : lock->second;
        bodies[b].links.push_back(lumped(lock != locks_.end(), q));
        walk(child, b, origin * joint_motion(*j, q));
      } else if (b != 0) {
        throw std::logic_error("urdf_file.cpp: joint '" + j->name + "' off the chain passed off_chain()");
      }
    }
  };
  walk(*base, 0, Pose{});
  const std::size_t n = bodies.size() - 1;
  if (n == 0) fail(0, "no moving joint between link '" + base->name + "' and link '" + tip->name + "'");
  if (n > static_cast<std::size_t>(kMaxDof))
    fail(0, "the chain has " + std::to_string(n) + " moving joints; at most " + std::to_string(kMaxDof) + " are supported");
  std::vector<Matrix3d> R_a(n + 1);
  for (std::size_t k = 1; k <= n; ++k) {
    const urdf::Joint& j = *joints[k];
    R_a[k] = z_onto(unit_axis(j));
    if (!bodies[k].has_inertial)
      fail(line_of_link(bodies[k].anchor), "link '" + bodies[k].anchor + "', moved by joint '" + j.name +
                                               "', has no <inertial>, nor has any link fixed to it");
  }

  robot.name = c_identifier(model_->getName());
  robot.convention = Convention::transforms;
  robot.source = path_;
  robot.urdf_base = base->name;
  robot.urdf_tip = tip->name;
  if (urdf_.gravity) robot.gravity = *urdf_.gravity;
  const Matrix3d base_rotation = G[1].R * R_a[1];
  UrdfReport& report = result.urdf.emplace();
  report.base = base->name;
  report.tip = tip->name;
  set_frame(report.frame_xyz, report.frame_rpy, {base_rotation, G[1].p});
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) robot.base_rotation[static_cast<std::size_t>(3 * r + c)] = base_rotation(r, c);
  for (std::size_t k = 1; k <= n; ++k) {
    const urdf::Joint& j = *joints[k];
    const Body& body = bodies[k];
    const Pose X = k < n ? G[k + 1] * Pose{R_a[k + 1], Vector3d::Zero()} : Pose{R_a[k], Vector3d::Zero()};
    const Pose C{R_a[k].transpose() * X.R, R_a[k].transpose() * X.p};
    if (!C.p.allFinite() || !X.p.allFinite() || !body.I_origin.allFinite() || !body.first_moment.allFinite())
      fail(line_of_joint(j.name), "joint '" + j.name + "': the chain's lengths or inertials overflow (a number near 1e308?)");
    if (!((C.R.transpose() * C.R - Matrix3d::Identity()).norm() <= 1e-9) || !(C.R.determinant() > 0))
      throw std::logic_error("urdf_file.cpp: C_" + std::to_string(k) + " is not a rotation");
    LinkDescription L;
    L.joint = j.type == urdf::Joint::PRISMATIC ? JointType::prismatic : JointType::revolute;
    L.joint_name = j.name;
    L.viscous = j.dynamics ? j.dynamics->damping : 0.0;
    if (!std::isfinite(L.viscous) || L.viscous < 0)
      fail(line_of_joint(j.name), "joint '" + j.name + "': dynamics damping " + number(L.viscous) +
                                      " is not a finite non-negative number");
    const double friction = j.dynamics ? j.dynamics->friction : 0.0;  // URDF's is symmetric Coulomb friction
    if (!std::isfinite(friction) || friction < 0)
      fail(line_of_joint(j.name), "joint '" + j.name + "': dynamics friction " + number(friction) +
                                      " is not a finite non-negative number");
    L.coulomb = {friction, -friction};
    L.mass = body.mass;
    const Vector3d com_anchor = body.mass > 0 ? Vector3d(body.first_moment / body.mass) : Vector3d::Zero();
    const Matrix3d I_com = body.I_origin - body.mass * (com_anchor.dot(com_anchor) * Matrix3d::Identity() -
                                                        com_anchor * com_anchor.transpose());
    const Vector3d com = X.R.transpose() * (com_anchor - X.p);
    const Matrix3d I = X.R.transpose() * I_com * X.R;
    L.com = {com.x(), com.y(), com.z()};
    L.inertia = {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)};
    for (int r = 0; r < 3; ++r) {
      L.p_C[static_cast<std::size_t>(r)] = C.p[r];
      for (int c = 0; c < 3; ++c) L.R_C[static_cast<std::size_t>(3 * r + c)] = C.R(r, c);
    }
    const bool finite = std::isfinite(L.mass) && std::all_of(L.com.begin(), L.com.end(), [](double v) { return std::isfinite(v); }) &&
                        std::all_of(L.inertia.begin(), L.inertia.end(), [](double v) { return std::isfinite(v); });
    if (!finite) fail(line_of_link(body.anchor), "link '" + body.anchor + "': its lumped inertial data overflow");
    robot.links.push_back(L);
    report.chain.push_back({body.links, {}, {}});
    set_frame(report.chain.back().frame_xyz, report.chain.back().frame_rpy, X);
  }
  report.ignored = ignored_;
  apply_friction(robot, options_.friction);
  result.warnings = std::move(warnings_);
  result.notes = std::move(notes_);
  return result;
}

}  // namespace

LoadResult parse_urdf(const std::string& text, const std::string& path, const UrdfOptions& urdf,
                      const LoadOptions& options) {
  return Reader(path, urdf, options).read(text);
}

}  // namespace dyngen
