// The `tdbn` Python module: the engine in the shapes notebooks use (docs/python.md). Every entry
// calls the engine functions `tdbn` calls, so the numbers and the error messages are the tool's.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/clip_observation.h"
#include "analysis/gait_analysis.h"
#include "core/atomic_file.h"
#include "gait/data_options.h"
#include "gait/gait_model.h"
#include "gait/gait_training.h"
#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"
#include "mocap/bvh_io.h"
#include "mocap/clip_file.h"
#include "synthesis/command_script.h"
#include "synthesis/gait_generator.h"
#include "synthesis/heading_script.h"
#include "synthesis/locomotion.h"
#include "synthesis/script_generation.h"

namespace py = pybind11;

namespace tdbn::python {
namespace {

// Raised for every refusal; its message is the one `tdbn` prints after "tdbn: error: ".
struct TdbnError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

template <class T>
T value_or_raise(Result<T> r) {
    if (!r) throw TdbnError(r.error().message);
    return std::move(r).value();
}

void raise_if(const Status& st) {
    if (!st) throw TdbnError(st.error().message);
}

// The frame rate an AMC file is read at, as the tool's --fps takes it.
void check_fps(double fps) {
    if (!(fps >= kMinFps && fps <= kMaxFps))
        throw TdbnError("--fps: " + std::to_string(fps) + " is not in 0.01..10000");
}

using Array = py::array_t<double>;

// frames x channels, from a channels x frames matrix.
Array frames_by_channels(const Eigen::MatrixXd& values) {
    Array out({values.cols(), values.rows()});
    auto a = out.mutable_unchecked<2>();
    for (Eigen::Index f = 0; f < values.cols(); ++f)
        for (Eigen::Index c = 0; c < values.rows(); ++c) a(f, c) = values(c, f);
    return out;
}

std::vector<std::string> channel_names(const Skeleton& s) {
    std::vector<std::string> names;
    for (int c = 0; c < s.channel_count(); ++c) names.push_back(s.channel_label(c));
    return names;
}

// A trained model, shared by the generators made from it.
struct Model {
    std::shared_ptr<const GaitModel> model;
    std::string source;
};

// A motion read from a file: values (frames x channels), the channel names, the rate.
struct Clip {
    Array values;
    std::vector<std::string> channels;
    double fps = 0;
    std::string source;
};

// One command, parsed once ("walk", "walk:0.25+run:0.75", "0.5" for a two-gait model).
struct Command {
    GaitCommand command;
    std::string text;
};

Command command_parse(const GaitModel& m, const std::string& text) {
    auto script = command_script_parse(text + "@0", m.gaits, m.styles);
    if (!script) throw TdbnError("command: " + script.error().message);
    return {command_at(script.value(), 0), text};
}

// Steps a model one command at a time, placed on the ground as Model.generate places it.
class Generator {
  public:
    Generator(const Model& m, const std::string& travel, bool foot_ik)
        : model_(m.model), generator_(*m.model) {
        LocomotionOptions walk;
        walk.travel = travel_mode_default(*model_);
        if (!travel.empty() && !travel_mode_parse(travel, walk.travel))
            throw TdbnError("--travel: unknown mode '" + travel + "' (feet, model or none)");
        walk.foot_ik = foot_ik;
        walk.edit_turn = !model_->config.turn_input;
        if (walk.travel != TravelMode::kNone || walk.foot_ik)
            locomotion_ = value_or_raise(Locomotion::create(*model_, walk));
    }

    // Advances one step under `command`; `heading` (degrees from the first step's facing) steers.
    // A model with a learned turn turns by its turn input, towards the heading.
    Array step(const Command& c, std::optional<double> heading) {
        GaitCommand command = c.command;
        if (model_->config.turn_input && locomotion_ && generator_.step_count() > 0)
            command.turn_rate = locomotion_->learned_turn_rate();
        generator_.step(command);
        const std::span<const double> in = generator_.frame();
        Array frame(static_cast<py::ssize_t>(in.size()));
        double* out = frame.mutable_data();
        if (!locomotion_) {
            std::copy(in.begin(), in.end(), out);
            return frame;
        }
        if (generator_.step_count() == 1) {
            locomotion_->reset(in);
            facing_ = locomotion_->heading();
        }
        if (heading) target_ = *heading;
        locomotion_->set_target_heading(facing_ + target_);
        locomotion_->apply(in, 1.0 / model_->step_rate(), {out, in.size()});
        return frame;
    }
    Array step_text(const std::string& text, std::optional<double> heading) {
        return step(command_parse(*model_, text), heading);
    }
    void reset() {
        generator_.reset();
        target_ = 0;
    }
    int steps() const { return generator_.step_count(); }
    Command command(const std::string& text) const { return command_parse(*model_, text); }

  private:
    std::shared_ptr<const GaitModel> model_;
    GaitGenerator generator_;
    std::optional<Locomotion> locomotion_;
    double facing_ = 0, target_ = 0;
};

Model load(const std::string& path) {
    return {std::make_shared<const GaitModel>(value_or_raise(gait_model_load(path))), path};
}

py::tuple generate(const Model& m, const std::string& commands, int steps,
                   const std::string& headings, const std::string& travel, bool foot_ik) {
    if (steps < 1 || steps > 100000)
        throw TdbnError("--steps: " + std::to_string(steps) + " is not in 1..100000");
    ScriptGenerationOptions o;
    o.commands = commands;
    o.headings = headings;
    o.travel = travel;
    o.foot_ik = foot_ik;
    o.steps = steps;
    const ScriptGeneration run = value_or_raise(script_generate(*m.model, o, m.source));
    return py::make_tuple(frames_by_channels(run.motion.values), channel_names(m.model->skeleton));
}

// "NAME=A,B" as the command line takes it; "NAME" alone without files (its clips by --labels).
std::string gait_option(const std::string& name, const std::vector<std::string>& files) {
    if (files.empty()) return name;
    std::string text = name + "=";
    for (std::size_t i = 0; i < files.size(); ++i) text += (i ? "," : "") + files[i];
    return text;
}

// `options` holds the data description but the gaits and held-out clips, given here by name.
Model train(const std::string& data, const std::vector<std::pair<std::string, py::object>>& gaits,
            const std::string& variant_text, std::uint64_t seed, int threads,
            const std::string& config_path, DataOptions options,
            const std::map<std::string, std::vector<std::string>>& held_out) {
    Variant variant = Variant::kOriginal;
    if (!variant_parse(variant_text, variant))
        throw TdbnError("unknown variant '" + variant_text + "' (original, r, s, rs)");
    if (threads < 1 || threads > 64)
        throw TdbnError("--threads: " + std::to_string(threads) + " is not in 1..64");
    for (const auto& [name, files] : gaits)
        options.gaits.push_back(gait_option(name, files.cast<std::vector<std::string>>()));
    for (const auto& [name, files] : held_out) options.held_out.push_back(gait_option(name, files));
    const GaitConfig config = value_or_raise(config_with_options(config_path, options, data));
    const TrainingSet set = value_or_raise(training_set_load(data, config));
    for (const std::string& w : set.warnings) PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1);
    GaitModel model;
    {
        py::gil_scoped_release unlocked;
        auto trained = gait_train(set, config, variant, seed, threads, {}, nullptr);
        if (!trained) throw TdbnError(trained.error().message + " (no model written)");
        model = std::move(trained).value();
    }
    return {std::make_shared<const GaitModel>(std::move(model)), "(trained)"};
}

py::dict analyze(const Model& m, const std::string& clip, const std::string& asf, double fps,
                 const GaitAnalysisOptions& options) {
    raise_if(gait_analysis_options_validate(options));
    check_fps(fps);
    const GaitModel& model = *m.model;
    const Skeleton skeleton = asf.empty() ? model.skeleton : value_or_raise(asf_read(asf));
    auto motion = clip_read(clip, skeleton, fps);
    if (!motion)
        throw TdbnError(motion.error().message + (asf.empty() && clip_is_bvh(clip)
                                                      ? " (give the clip's own skeleton with asf=)"
                                                      : ""));
    const ObservedClip observed =
        value_or_raise(clip_observe(model, skeleton, motion.value(), clip));
    for (const std::string& w : observed.warnings) PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1);
    const GaitAnalysis r = gait_analyse(model, observed, options);
    py::dict out;
    out["gaits"] = model.gaits.names;
    out["step_rate"] = r.step_rate;
    out["first_step"] = r.first_step;
    out["posterior"] = frames_by_channels(r.posterior);  // steps x gaits
    out["gait"] = r.gait;
    out["prediction_error"] = r.prediction_error;
    py::list switches;
    for (const GaitSwitch& s : r.switches)
        switches.append(py::make_tuple(s.step, model.gaits.names[static_cast<std::size_t>(s.from)],
                                       model.gaits.names[static_cast<std::size_t>(s.to)]));
    out["switches"] = switches;
    out["warnings"] = observed.warnings;
    return out;
}

Clip read_bvh(const std::string& path, double metres_per_unit) {
    BvhReadOptions o;
    o.metres_per_unit = metres_per_unit;
    const BvhData d = value_or_raise(bvh_read(path, o));
    return {frames_by_channels(d.motion.values), channel_names(d.skeleton), d.motion.fps, path};
}

Clip read_amc(const std::string& path, const std::string& asf, double fps) {
    check_fps(fps);
    const Skeleton s = value_or_raise(asf_read(asf));
    AmcReadOptions o;
    o.fps = fps;
    const Motion m = value_or_raise(amc_read(path, s, o));
    return {frames_by_channels(m.values), channel_names(s), m.fps, path};
}

}  // namespace
}  // namespace tdbn::python

PYBIND11_MODULE(tdbn, mod) {
    using namespace tdbn;
    using namespace tdbn::python;
    mod.doc() = "Temporal Deep Belief Network gait synthesis and analysis (docs/python.md)";
    py::register_exception<TdbnError>(mod, "Error", PyExc_ValueError);

    py::class_<Command>(mod, "Command", "A command parsed once for a model's gaits")
        .def_readonly("text", &Command::text)
        .def("__repr__", [](const Command& c) { return "tdbn.Command('" + c.text + "')"; });

    py::class_<Model>(mod, "Model", "A trained gait model (.tdbn)")
        .def_property_readonly("gaits", [](const Model& m) { return m.model->gaits.names; })
        .def_property_readonly("styles", [](const Model& m) { return m.model->styles.names; })
        .def_property_readonly("learned_turn",
                               [](const Model& m) { return m.model->config.turn_input; })
        .def_property_readonly("variant",
                               [](const Model& m) { return variant_name(m.model->variant); })
        .def_property_readonly("seed", [](const Model& m) { return m.model->seed; })
        .def_property_readonly("step_rate", [](const Model& m) { return m.model->step_rate(); })
        .def_property_readonly("channels",
                               [](const Model& m) { return channel_names(m.model->skeleton); })
        .def("generate", &generate, py::arg("commands") = "", py::arg("steps") = 300,
             py::arg("headings") = "0@0", py::arg("travel") = "", py::arg("foot_ik") = true,
             "(frames x channels array, channel names) as `tdbn generate --csv` writes them")
        .def(
            "generator",
            [](const Model& m, const std::string& travel, bool foot_ik) {
                return Generator(m, travel, foot_ik);
            },
            py::arg("travel") = "", py::arg("foot_ik") = true,
            "A generator stepped one command at a time")
        .def(
            "save",
            [](const Model& m, const std::string& path, bool overwrite) {
                raise_if(file_write_atomic(path, model_file_encode(gait_model_to_file(*m.model)),
                                           overwrite));
            },
            py::arg("path"), py::arg("overwrite") = false,
            "Writes the model as `tdbn train --out` does")
        .def("__repr__", [](const Model& m) {
            return "tdbn.Model('" + m.source + "', variant " + variant_name(m.model->variant) +
                   ", gaits " + m.model->gaits.listed() + ")";
        });

    py::class_<Generator>(mod, "Generator")
        .def("step", &Generator::step, py::arg("command"), py::arg("heading") = py::none(),
             "One step under a Command; returns the frame (channel values)")
        .def("step", &Generator::step_text, py::arg("command"), py::arg("heading") = py::none(),
             "One step under a command text such as 'walk' or 'walk:0.5+run:0.5'")
        .def("command", &Generator::command, py::arg("text"), "Parses a command once")
        .def("reset", &Generator::reset, "Back to the seed history and step 0")
        .def_property_readonly("steps", &Generator::steps);

    py::class_<Clip>(mod, "Clip", "Motion read from a file")
        .def_readonly("values", &Clip::values)
        .def_readonly("channels", &Clip::channels)
        .def_readonly("fps", &Clip::fps)
        .def_readonly("source", &Clip::source);

    mod.def("load", &load, py::arg("path"), "Reads a .tdbn model");
    mod.def("read_bvh", &read_bvh, py::arg("path"), py::arg("metres_per_unit") = 0.01);
    mod.def("read_amc", &read_amc, py::arg("path"), py::arg("asf"), py::arg("fps") = 120.0);
    mod.def(
        "train",
        [](const std::string& data, const py::dict& gaits, const std::string& variant,
           std::uint64_t seed, int threads, const std::string& config, const std::string& skeleton,
           const std::map<std::string, std::vector<std::string>>& held_out,
           const std::string& seed_clip, const std::string& labels,
           const std::vector<std::string>& styles, const py::dict& rig) {
            std::vector<std::pair<std::string, py::object>> ordered;  // dicts keep their order
            for (auto item : gaits)
                ordered.emplace_back(item.first.cast<std::string>(),
                                     py::reinterpret_borrow<py::object>(item.second));
            DataOptions options;
            options.skeleton = skeleton;
            options.seed_clip = seed_clip;
            options.labels = labels;
            options.styles = styles;
            for (auto item : rig)
                options.rig.push_back(item.first.cast<std::string>() + "=" +
                                      item.second.cast<std::string>());
            return train(data, ordered, variant, seed, threads, config, std::move(options),
                         held_out);
        },
        py::arg("data"), py::arg("gaits") = py::dict(), py::arg("variant") = "original",
        py::arg("seed") = 1, py::arg("threads") = 2, py::arg("config") = "",
        py::arg("skeleton") = "",
        py::arg("held_out") = std::map<std::string, std::vector<std::string>>{},
        py::arg("seed_clip") = "", py::arg("labels") = "",
        py::arg("styles") = std::vector<std::string>{}, py::arg("rig") = py::dict(),
        "Trains as `tdbn train` does with the same options (--labels, --style, --rig ROLE=JOINT "
        "as a dict); gaits in control order");
    mod.def(
        "analyze",
        [](const Model& m, const std::string& clip, const std::string& asf, double fps, int rollout,
           double switch_probability, double evidence_scale) {
            GaitAnalysisOptions o;
            o.rollout_steps = rollout;
            o.switch_probability = switch_probability;
            o.evidence_scale = evidence_scale;
            return analyze(m, clip, asf, fps, o);
        },
        py::arg("model"), py::arg("clip"), py::arg("asf") = "", py::arg("fps") = 120.0,
        py::arg("rollout") = GaitAnalysisOptions{}.rollout_steps,
        py::arg("switch_probability") = GaitAnalysisOptions{}.switch_probability,
        py::arg("evidence_scale") = GaitAnalysisOptions{}.evidence_scale,
        "Posterior per gait per step (steps x gaits) as `tdbn analyze --csv` gives it");
}
