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
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <sstream>

namespace dyngen {
namespace {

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

std::string number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string c_identifier(const std::string& name) {
  std::string out;
  for (char ch : name) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "robot_" + out;
  return out;
}

bool movable_type(int type) {
  return type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS || type == urdf::Joint::PRISMATIC;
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
  double mass = 0;
  Vector3d first_moment = Vector3d::Zero();  // sum of m c, in the anchor frame
  Matrix3d I_origin = Matrix3d::Zero();      // about the anchor origin, anchor axes
};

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
  int line_of_joint(const std::string& name) const { return lookup(joint_lines_, name); }
  int line_of_link(const std::string& name) const { return lookup(link_lines_, name); }
  static int lookup(const std::map<std::string, int>& m, const std::string& k) {
    const auto it = m.find(k);
    return it == m.end() ? 0 : it->second;
  }

  void scan_xml(const std::string& text);
  void refuse_percent(const TiXmlElement* e) const;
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
  std::map<std::string, int> joint_lines_, link_lines_, inertial_lines_;
  std::map<std::string, double> locks_;
  urdf::ModelInterfaceSharedPtr model_;
};

// Lines of the elements, and the tree checks urdfdom leaves out: it silently keeps the last
// parent of a link that has two, and says only "no root" for a cycle.
// urdfdom 3.0 hands console_bridge messages that contain attribute values as the printf format
// (fixed in urdfdom 5.1, ros/urdfdom pull requests 243 and 244): "%s" there crashes, "%n" writes.
// The values are checked as tinyxml decodes them, so that "&#37;" counts too.
void Reader::refuse_percent(const TiXmlElement* e) const {
  for (; e; e = e->NextSiblingElement()) {
    for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next())
      if (std::strchr(a->Value(), '%'))
        fail(e->Row(), "<" + std::string(e->Value()) + "> attribute '" + a->Name() +
                           "': a '%' is not supported (urdfdom 3.0 would take the value for a printf format)");
    refuse_percent(e->FirstChildElement());
  }
}

void Reader::scan_xml(const std::string& text) {
  TiXmlDocument doc;
  // tinyxml 2.6 reads up to 3 bytes past a truncated UTF-8 sequence at the end: pad with NULs.
  const std::string padded = text + std::string(4, '\0');
  doc.Parse(padded.c_str(), nullptr, TIXML_ENCODING_UNKNOWN);  // the file's declaration decides
  if (doc.Error()) {
    const std::string where = doc.ErrorRow() > 0
                                  ? ":" + std::to_string(doc.ErrorRow()) + ":" + std::to_string(doc.ErrorCol())
                                  : "";
    throw RobotFileError(path_ + where + ": XML syntax error: " + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot") fail(robot ? robot->Row() : 0, "the root element is not <robot>");
  refuse_percent(robot);
  std::map<std::string, std::string> parent_joint;  // child link -> joint
  std::map<std::string, std::string> parent_link;
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const char* name = e->Attribute("name");
    if (!name) continue;  // urdfdom names what is missing
    if (std::string(e->Value()) == "link") {
      link_lines_[name] = e->Row();
      if (const TiXmlElement* in = e->FirstChildElement("inertial")) inertial_lines_[name] = in->Row();
    } else if (std::string(e->Value()) == "joint") {
      joint_lines_[name] = e->Row();
      const TiXmlElement* child = e->FirstChildElement("child");
      const TiXmlElement* parent = e->FirstChildElement("parent");
      if (!child || !child->Attribute("link") || !parent || !parent->Attribute("link")) continue;
      const std::string c = child->Attribute("link");
      if (const auto it = parent_joint.find(c); it != parent_joint.end())
        fail(e->Row(), "joint '" + std::string(name) + "': link '" + c + "' is already the child of joint '" +
                           it->second + "' (line " + std::to_string(line_of_joint(it->second)) +
                           "): closed kinematic loops are not supported, the links must form a tree");
      parent_joint[c] = name;
      parent_link[c] = parent->Attribute("link");
    }
  }
  // Walk up from every link: reaching a link twice on one walk is a cycle. A walk stops at a
  // link an earlier walk has cleared, so that the whole check is linear.
  std::set<std::string> cleared;
  for (const auto& [start, line] : link_lines_) {
    std::set<std::string> seen{start};
    for (auto it = parent_link.find(start); it != parent_link.end() && !cleared.count(it->first);
         it = parent_link.find(it->second))
      if (!seen.insert(it->second).second)
        fail(line_of_joint(parent_joint[it->first]), "joint '" + parent_joint[it->first] +
                                                         "' closes a kinematic loop through link '" + it->second +
                                                         "': the links must form a tree");
    cleared.insert(seen.begin(), seen.end());
  }
}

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
  const int line = lookup(inertial_lines_, link.name);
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

// tinyxml 2.6 steps over a whole UTF-8 sequence by its lead byte even where the text ends first
// (TiXmlBase::GetChar) and reads past the buffer; urdfdom parses the text with it again. So both
// get only well-formed UTF-8 without NUL bytes, which is all XML 1.0 allows anyway.
void check_utf8(const std::string& path, const std::string& text) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    std::size_t len = b < 0x80 ? 1 : b >= 0xC2 && b <= 0xDF ? 2 : b >= 0xE0 && b <= 0xEF ? 3 : b >= 0xF0 && b <= 0xF4 ? 4 : 0;
    char32_t c = len == 1 ? b : b & (len == 2 ? 0x1Fu : len == 3 ? 0x0Fu : 0x07u);
    for (std::size_t k = 1; len && k < len; ++k) {
      const auto cont = i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0;
      if ((cont & 0xC0) != 0x80)
        len = 0;
      else
        c = (c << 6) | (cont & 0x3Fu);
    }
    if (len && ((len == 3 && c < 0x800) || (len == 4 && (c < 0x10000 || c > 0x10FFFF)) || (c >= 0xD800 && c <= 0xDFFF)))
      len = 0;
    if (b == 0 || len == 0) {
      char what[64];
      std::snprintf(what, sizeof what, b == 0 ? "a NUL byte" : "not UTF-8 (byte 0x%02X)", b);
      throw RobotFileError(path + ":" + std::to_string(line) + ":" + std::to_string(column) +
                           ": XML syntax error: " + what + "; a URDF file must be UTF-8");
    }
    if (b == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += len;
  }
}

// urdfdom 3.0 hands its messages, which quote the file's attribute values, to console_bridge as
// printf formats: a '%' there is a format-string attack ("%n" writes; found by fuzzing). So a '%'
// is allowed in comments only.
void check_no_percent(const std::string& path, const std::string& text) {
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 4, "<!--") == 0) {
      const std::size_t end = text.find("-->", i + 4);
      for (std::size_t k = i; k < std::min(end, text.size()); ++k) line += text[k] == '\n';
      if (end == std::string::npos) return;  // tinyxml reports the unclosed comment
      i = end + 2;
      continue;
    }
    if (text[i] == '\n') ++line;
    if (text[i] == '%')
      throw RobotFileError(path + ":" + std::to_string(line) +
                           ": '%' outside a comment: urdfdom 3.0 would pass it to printf as a format; remove it");
  }
}

LoadResult Reader::read(const std::string& text) {
  check_utf8(path_, text);
  check_no_percent(path_, text);
  scan_xml(text);
  {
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
  for (const auto& [name, value] : urdf_.locks) {
    const auto it = model_->joints_.find(name);
    if (it == model_->joints_.end()) fail(0, "--lock: no joint named '" + name + "'");
    if (!movable_type(it->second->type)) fail(line_of_joint(name), "--lock: joint '" + name + "' does not move");
    if (!std::isfinite(value)) fail(0, "--lock: the position of joint '" + name + "' is not finite");
    unit_axis(*it->second);
    if (!locks_.emplace(name, value).second) fail(0, "--lock: joint '" + name + "' is locked twice");
  }
  const urdf::LinkConstSharedPtr base = urdf_.base.empty() ? model_->getRoot() : find_link(urdf_.base, "--base");
  for (const auto& [name, joint] : model_->joints_)
    if (joint->mimic && movable_type(joint->type) && !locks_.count(name))
      fail(line_of_joint(name), "joint '" + name + "' mimics joint '" + joint->mimic->joint_name +
                                    "': coupled joints are not supported; fix it with --lock " + name + "=POSITION");

  // Every joint below the base must be one we can handle; collect the tips of moving chains.
  std::vector<std::string> tips;
  std::function<bool(const urdf::Link&)> scan = [&](const urdf::Link& link) {
    bool moving_below = false;
    for (const urdf::JointSharedPtr& j : link.child_joints) {
      if (!movable_type(j->type) && j->type != urdf::Joint::FIXED)
        fail(line_of_joint(j->name), "joint '" + j->name +
                                         "': only revolute, continuous, prismatic and fixed joints are supported");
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
    on_chain.insert(l->name);
  }

  // Walk the tree from the base: a moving joint on the chain starts the next body; anything else
  // is fixed to the body it hangs from. T is the current link's frame in its body's anchor frame.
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
      if (!moves(*j)) {
        const auto lock = locks_.find(j->name);
        walk(child, b, origin * joint_motion(*j, lock == locks_.end() ? 0.0 : lock->second));
      } else if (on_chain.count(child.name)) {
        bodies.push_back({child.name});
        G.push_back(origin);
        joints.push_back(j.get());
        walk(child, bodies.size() - 1, Pose{});
      } else {
        fail(line_of_joint(j->name), "joint '" + j->name + "' moves link '" + child.name +
                                         "', which is not on the chain from '" + base->name + "' to '" + tip->name +
                                         "': fix it with --lock " + j->name + "=POSITION, or choose another --tip");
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
  if (urdf_.gravity) robot.gravity = *urdf_.gravity;
  const Matrix3d base_rotation = G[1].R * R_a[1];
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
  }
  result.warnings = std::move(warnings_);
  return result;
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw RobotFileError(path + ": cannot read robot file: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RobotFileError(path + ": cannot open robot file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

LoadResult parse_urdf(const std::string& text, const std::string& path, const UrdfOptions& urdf,
                      const LoadOptions& options) {
  return Reader(path, urdf, options).read(text);
}

LoadResult load_urdf_file(const std::string& path, const UrdfOptions& urdf, const LoadOptions& options) {
  return parse_urdf(read_file(path), path, urdf, options);
}

bool is_urdf_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return ext == ".urdf";
}

LoadResult load_robot(const std::string& path, const UrdfOptions& urdf, const LoadOptions& options) {
  if (is_urdf_path(path)) return load_urdf_file(path, urdf, options);
  if (!urdf.base.empty() || !urdf.tip.empty() || urdf.gravity || !urdf.locks.empty())
    throw RobotFileError(path + ": --base, --tip, --gravity and --lock apply to URDF files only");
  return load_robot_file(path, options);
}

}  // namespace dyngen
