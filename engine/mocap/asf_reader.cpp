#include "mocap/asf_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/text_scanner.h"

namespace tdbn {
namespace {

struct RawBone {
    std::size_t line = 0;  // line of `begin`
    std::string name;
    Vec3 direction = Vec3::Zero();
    double length = 0.0;
    Vec3 axis_angles = Vec3::Zero();
    std::string axis_order = "XYZ";
    std::vector<Channel> dofs;
    std::vector<ChannelLimit> limits;
    bool has_name = false, has_direction = false, has_length = false;
};

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

[[noreturn]] void fail(std::size_t line, std::string what) {
    throw ParseFailure{line, std::move(what)};
}

Channel parse_channel(std::string_view token, std::size_t line) {
    const std::string t = lower(token);
    if (t == "tx") return Channel::kTx;
    if (t == "ty") return Channel::kTy;
    if (t == "tz") return Channel::kTz;
    if (t == "rx") return Channel::kRx;
    if (t == "ry") return Channel::kRy;
    if (t == "rz") return Channel::kRz;
    if (t == "l") fail(line, "dof 'l' (bone stretching) is not supported");
    fail(line, "unknown dof " + quote_token(token) + " (expected rx ry rz tx ty tz)");
}

// "XYZ" -> rotation with X applied first: C = R_z R_y R_x.
Mat3 axis_frame(const Vec3& angles_deg, std::string_view order, std::size_t line) {
    const std::string o = lower(order);
    if (o.size() != 3 || std::count(o.begin(), o.end(), 'x') != 1 ||
        std::count(o.begin(), o.end(), 'y') != 1 || std::count(o.begin(), o.end(), 'z') != 1)
        fail(line, "axis order " + quote_token(order) + " is not a permutation of XYZ");
    Mat3 c = Mat3::Identity();
    for (char ch : o) {
        const int axis = ch - 'x';
        c = axis_rotation(axis, angles_deg[axis]) * c;
    }
    return c;
}

double parse_limit(std::string_view token, std::size_t line) {
    const std::string t = lower(token);
    if (t == "inf" || t == "+inf") return std::numeric_limits<double>::infinity();
    if (t == "-inf") return -std::numeric_limits<double>::infinity();
    return parse_finite(token, line, "limit");
}

class AsfParser {
  public:
    AsfParser(std::string_view text) : scan_(text) {}

    SkeletonDesc parse() {
        std::string_view line;
        bool have_root = false, have_bones = false, have_hierarchy = false;
        while (scan_.next_line(line)) {
            const std::string_view t = trim(line);
            if (t.empty() || t[0] == '#') continue;
            if (t[0] != ':')
                fail(scan_.line_number(), "expected a section keyword, found " + quote_token(t));
            split_fields(t, f_);
            const std::string key = lower(f_[0]);
            if (key == ":units")
                parse_units();
            else if (key == ":root") {
                parse_root();
                have_root = true;
            } else if (key == ":bonedata") {
                parse_bonedata();
                have_bones = true;
            } else if (key == ":hierarchy") {
                parse_hierarchy();
                have_hierarchy = true;
            } else if (key == ":name" && f_.size() > 1)
                name_ = std::string(f_[1]);
            else
                skip_section();  // :version, :documentation and unknown sections
        }
        const std::size_t last = std::max<std::size_t>(scan_.line_number(), 1);
        if (!have_root) fail(last, "missing :root section");
        if (!have_bones) fail(last, "missing :bonedata section");
        if (!have_hierarchy) fail(last, "missing :hierarchy section");
        return build_desc();
    }

  private:
    bool next_content(std::string_view& t) {
        std::string_view line;
        while (scan_.next_line(line)) {
            t = trim(line);
            if (t.empty() || t[0] == '#') continue;
            return true;
        }
        return false;
    }

    void skip_section() {
        std::string_view t;
        while (next_content(t)) {
            if (t[0] == ':') {
                scan_.unread();
                return;
            }
        }
    }

    double angle_to_deg(double v) const {
        return degrees_ ? v : v * (180.0 / 3.14159265358979323846);
    }

    void parse_units() {
        std::string_view t;
        while (next_content(t)) {
            if (t[0] == ':') {
                scan_.unread();
                return;
            }
            split_fields(t, f_);
            const std::size_t ln = scan_.line_number();
            if (f_.size() != 2) fail(ln, "expected 'key value' in :units, found " + quote_token(t));
            const std::string key = lower(f_[0]);
            if (key == "mass")
                parse_finite(f_[1], ln, "mass");
            else if (key == "length") {
                length_ = parse_finite(f_[1], ln, "length unit");
                if (!(length_ > 0))
                    fail(ln, "length unit must be positive, found " + quote_token(f_[1]));
            } else if (key == "angle") {
                const std::string v = lower(f_[1]);
                if (v == "deg" || v == "degree" || v == "degrees")
                    degrees_ = true;
                else if (v == "rad" || v == "radian" || v == "radians")
                    degrees_ = false;
                else
                    fail(ln, "angle unit must be deg or rad, found " + quote_token(f_[1]));
            } else {
                fail(ln, "unknown unit " + quote_token(f_[0]));
            }
        }
    }

    Vec3 parse_vec3(std::size_t first, std::size_t ln, std::string_view what) {
        if (f_.size() < first + 3) fail(ln, std::string(what) + " needs 3 numbers");
        return Vec3(parse_finite(f_[first], ln, what), parse_finite(f_[first + 1], ln, what),
                    parse_finite(f_[first + 2], ln, what));
    }

    void parse_root() {
        std::string_view t;
        bool have_order = false;
        while (next_content(t)) {
            if (t[0] == ':') {
                scan_.unread();
                break;
            }
            split_fields(t, f_);
            const std::size_t ln = scan_.line_number();
            const std::string key = lower(f_[0]);
            if (key == "order") {
                root_channels_.clear();
                for (std::size_t i = 1; i < f_.size(); ++i)
                    root_channels_.push_back(parse_channel(f_[i], ln));
                if (root_channels_.empty()) fail(ln, "root order lists no channels");
                have_order = true;
            } else if (key == "axis") {
                if (f_.size() != 2) fail(ln, "root axis needs one order such as XYZ");
                root_axis_order_ = std::string(f_[1]);
                axis_frame(Vec3::Zero(), root_axis_order_, ln);
            } else if (key == "position") {
                if (f_.size() != 4) fail(ln, "root position needs 3 numbers");
                root_position_ = parse_vec3(1, ln, "root position");
                if (!(root_position_.cwiseAbs().maxCoeff() <= 1e6))
                    fail(ln, "root position is beyond any length of motion (at most 1e6 units)");
            } else if (key == "orientation") {
                if (f_.size() != 4) fail(ln, "root orientation needs 3 numbers");
                root_orientation_ = parse_vec3(1, ln, "root orientation");
                if (!(root_orientation_.cwiseAbs().maxCoeff() <= 1e6))
                    fail(ln, "root orientation is beyond any angle (at most 1e6)");
                root_orientation_line_ = ln;
            } else {
                fail(ln, "unknown :root field " + quote_token(f_[0]));
            }
        }
        if (!have_order) fail(scan_.line_number(), ":root has no order");
    }

    void parse_bonedata() {
        std::string_view t;
        while (next_content(t)) {
            if (t[0] == ':') {
                scan_.unread();
                return;
            }
            split_fields(t, f_);
            if (lower(f_[0]) != "begin" || f_.size() != 1)
                fail(scan_.line_number(), "expected 'begin' in :bonedata, found " + quote_token(t));
            if (bones_.size() + 1 >= static_cast<std::size_t>(kMaxJoints))
                fail(scan_.line_number(), "more than " + std::to_string(kMaxJoints - 1) + " bones");
            bones_.push_back(parse_bone());
        }
    }

    RawBone parse_bone() {
        RawBone b;
        b.line = scan_.line_number();
        std::string_view t;
        for (;;) {
            if (!next_content(t))
                fail(scan_.line_number(),
                     "bone block starting at line " + std::to_string(b.line) + " has no 'end'");
            if (t[0] == ':')
                fail(scan_.line_number(),
                     "bone block starting at line " + std::to_string(b.line) + " has no 'end'");
            split_fields(t, f_);
            const std::size_t ln = scan_.line_number();
            const std::string key = lower(f_[0]);
            if (key == "end") break;
            if (key == "id") {
                if (f_.size() != 2) fail(ln, "id needs one value");
                parse_count(f_[1], ln, "bone id", 1 << 30);
            } else if (key == "name") {
                if (f_.size() != 2) fail(ln, "name needs one word");
                b.name = std::string(f_[1]);
                b.has_name = true;
            } else if (key == "direction") {
                if (f_.size() != 4) fail(ln, "direction needs 3 numbers");
                b.direction = parse_vec3(1, ln, "direction");
                b.has_direction = true;
            } else if (key == "length") {
                if (f_.size() != 2) fail(ln, "length needs one number");
                b.length = parse_finite(f_[1], ln, "length");
                if (b.length < 0) fail(ln, "bone length is negative");
                if (b.length > 1e6) fail(ln, "bone length " + quote_token(f_[1]) + " is absurd");
                b.has_length = true;
            } else if (key == "axis") {
                if (f_.size() != 5) fail(ln, "axis needs 3 angles and an order such as XYZ");
                b.axis_angles = parse_vec3(1, ln, "axis");
                if (!(b.axis_angles.cwiseAbs().maxCoeff() <= 1e6))
                    fail(ln, "axis angle is beyond any angle (at most 1e6)");
                b.axis_order = std::string(f_[4]);
                axis_frame(Vec3::Zero(), b.axis_order, ln);
                b.axis_angles = Vec3(angle_to_deg(b.axis_angles[0]), angle_to_deg(b.axis_angles[1]),
                                     angle_to_deg(b.axis_angles[2]));
            } else if (key == "dof") {
                b.dofs.clear();
                if (f_.size() < 2) fail(ln, "dof lists no channels");
                if (f_.size() > 1 + kMaxJointChannels) fail(ln, "dof lists more than 6 channels");
                for (std::size_t i = 1; i < f_.size(); ++i) {
                    const Channel c = parse_channel(f_[i], ln);
                    if (std::find(b.dofs.begin(), b.dofs.end(), c) != b.dofs.end())
                        fail(ln, "dof " + quote_token(f_[i]) + " listed twice");
                    b.dofs.push_back(c);
                }
            } else if (key == "limits") {
                parse_limits(b, t, ln);
            } else if (key == "bodymass" || key == "cofmass") {
                // Accepted and ignored.
            } else {
                fail(ln, "unknown bone field " + quote_token(f_[0]));
            }
        }
        const std::size_t ln = scan_.line_number();
        if (!b.has_name) fail(b.line, "bone has no name");
        if (!b.has_direction) fail(b.line, "bone '" + b.name + "' has no direction");
        if (!b.has_length) fail(b.line, "bone '" + b.name + "' has no length");
        const double norm = b.direction.norm();
        if (norm < 1e-12 && b.length > 0)
            fail(b.line, "bone '" + b.name + "' has a zero direction");
        if (norm >= 1e-12) b.direction /= norm;
        if (!b.limits.empty() && b.limits.size() != b.dofs.size())
            fail(ln, "bone '" + b.name + "' has " + std::to_string(b.limits.size()) +
                         " limits for " + std::to_string(b.dofs.size()) + " dofs");
        return b;
    }

    // "limits (a b)" followed by one "(a b)" line per further dof.
    void parse_limits(RawBone& b, std::string_view first_line, std::size_t ln) {
        if (b.dofs.empty()) fail(ln, "limits before dof");
        std::string text(first_line.substr(first_line.find_first_of("lL") + 6));
        for (std::size_t k = 1; k < b.dofs.size(); ++k) {
            std::string_view t;
            if (!next_content(t)) fail(scan_.line_number(), "limits end early");
            if (t[0] != '(')
                fail(scan_.line_number(), "expected '(min max)' limit, found " + quote_token(t));
            text += ' ';
            text += t;
        }
        for (char& c : text)
            if (c == '(' || c == ')') c = ' ';
        std::vector<std::string_view> nums;
        split_fields(text, nums);
        const std::size_t end_ln = scan_.line_number();
        if (nums.size() != 2 * b.dofs.size())
            fail(end_ln, "limits need " + std::to_string(2 * b.dofs.size()) + " numbers, found " +
                             std::to_string(nums.size()));
        b.limits.clear();
        for (std::size_t k = 0; k < b.dofs.size(); ++k) {
            double lo = parse_limit(nums[2 * k], end_ln), hi = parse_limit(nums[2 * k + 1], end_ln);
            if (channel_is_rotation(b.dofs[k]) && !degrees_) {
                lo = angle_to_deg(lo);
                hi = angle_to_deg(hi);
            }
            if (lo > hi) fail(end_ln, "limit minimum exceeds maximum");
            b.limits.push_back({lo, hi});
        }
    }

    void parse_hierarchy() {
        std::string_view t;
        if (!next_content(t) || lower(t) != "begin")
            fail(scan_.line_number(), ":hierarchy must start with 'begin'");
        for (;;) {
            if (!next_content(t) || t[0] == ':')
                fail(scan_.line_number(), ":hierarchy has no 'end'");
            split_fields(t, f_);
            const std::size_t ln = scan_.line_number();
            if (lower(f_[0]) == "end" && f_.size() == 1) break;
            if (f_.size() < 2)
                fail(ln, "hierarchy line needs a parent and children, found " + quote_token(t));
            std::vector<std::string> names;
            for (auto v : f_) names.emplace_back(v);
            links_.push_back({ln, std::move(names)});
        }
    }

    SkeletonDesc build_desc() {
        std::unordered_map<std::string, int> index;  // bone name -> bones_ index
        for (std::size_t i = 0; i < bones_.size(); ++i) {
            if (bones_[i].name == "root") fail(bones_[i].line, "a bone may not be called 'root'");
            if (!index.emplace(bones_[i].name, static_cast<int>(i)).second)
                fail(bones_[i].line, "duplicate bone '" + bones_[i].name + "'");
        }
        // parent_of[i]: -1 root, -2 unassigned, else bone index.
        std::vector<int> parent_of(bones_.size(), -2);
        std::vector<std::size_t> link_line(bones_.size(), 0);
        std::vector<std::vector<int>> children(bones_.size() + 1);  // last slot: root
        for (const auto& [ln, names] : links_) {
            int parent;
            if (names[0] == "root")
                parent = -1;
            else {
                auto it = index.find(names[0]);
                if (it == index.end()) fail(ln, "unknown bone '" + names[0] + "' in :hierarchy");
                parent = it->second;
            }
            for (std::size_t k = 1; k < names.size(); ++k) {
                auto it = index.find(names[k]);
                if (it == index.end()) fail(ln, "unknown bone '" + names[k] + "' in :hierarchy");
                const int c = it->second;
                if (parent_of[c] != -2) fail(ln, "bone '" + names[k] + "' has two parents");
                if (c == parent) fail(ln, "bone '" + names[k] + "' is its own parent");
                parent_of[c] = parent;
                link_line[c] = ln;
                children[parent < 0 ? bones_.size() : parent].push_back(c);
            }
        }
        SkeletonDesc d;
        d.name = name_;
        d.metres_per_unit = asf_metres_per_unit(length_);
        d.convention = EulerConvention::kFirstAppliedFirst;
        JointDesc root;
        root.name = "root";
        root.offset = root_position_;
        root.axis =
            axis_frame(Vec3(angle_to_deg(root_orientation_[0]), angle_to_deg(root_orientation_[1]),
                            angle_to_deg(root_orientation_[2])),
                       root_axis_order_, root_orientation_line_);
        root.channels = root_channels_;
        d.joints.push_back(root);
        // Depth-first from the root, children in file order.
        std::vector<int> joint_of(bones_.size(), -1);
        std::vector<std::pair<int, int>> stack;  // (bone, parent joint)
        const auto& root_children = children[bones_.size()];
        for (auto it = root_children.rbegin(); it != root_children.rend(); ++it)
            stack.push_back({*it, 0});
        while (!stack.empty()) {
            const auto [b, pj] = stack.back();
            stack.pop_back();
            const RawBone& rb = bones_[b];
            JointDesc j;
            j.name = rb.name;
            j.parent = pj;
            const int pb = parent_of[b];
            j.offset = pb < 0 ? Vec3::Zero() : Vec3(bones_[pb].direction * bones_[pb].length);
            j.axis = axis_frame(rb.axis_angles, rb.axis_order, rb.line);
            j.channels = rb.dofs;
            j.limits = rb.limits;
            if (children[b].empty()) j.end_site = rb.direction * rb.length;
            joint_of[b] = static_cast<int>(d.joints.size());
            d.joints.push_back(std::move(j));
            for (auto it = children[b].rbegin(); it != children[b].rend(); ++it)
                stack.push_back({*it, joint_of[b]});
        }
        for (std::size_t i = 0; i < bones_.size(); ++i) {
            if (joint_of[i] >= 0) continue;
            if (parent_of[i] == -2)
                fail(bones_[i].line, "bone '" + bones_[i].name + "' does not appear in :hierarchy");
            fail(link_line[i], "bone '" + bones_[i].name +
                                   "' is not connected to the root (cycle in :hierarchy)");
        }
        return d;
    }

    TextScanner scan_;
    std::vector<std::string_view> f_;
    std::string name_;
    double length_ = 1.0;
    bool degrees_ = true;
    std::vector<Channel> root_channels_;
    std::string root_axis_order_ = "XYZ";
    Vec3 root_position_ = Vec3::Zero(), root_orientation_ = Vec3::Zero();
    std::size_t root_orientation_line_ = 0;
    std::vector<RawBone> bones_;
    std::vector<std::pair<std::size_t, std::vector<std::string>>> links_;
};

}  // namespace

Result<Skeleton> asf_parse(std::string_view text, const std::string& source) {
    if (auto binary = text_reject_binary(text, source)) return *binary;
    try {
        AsfParser parser(text);
        SkeletonDesc desc = parser.parse();
        return skeleton_build(desc, source);
    } catch (const ParseFailure& f) {
        return Error{source + ":" + std::to_string(f.line) + ": " + f.what};
    }
}

Result<Skeleton> asf_read(const std::string& path) {
    auto text = file_read_all(path, std::size_t(64) << 20);
    if (!text) return text.error();
    if (text.value().empty()) return Error{path + ":1: empty file"};
    return asf_parse(text.value(), path);
}

}  // namespace tdbn
