// kinema record --device SERIAL|emulator|replay:FILE -o OUT.bvh --seconds N [--height CM] [--pose npose|tpose]
//               [--calibration-seconds S] [--countdown S] [--rate HZ] [--fast]
// Calibrates (countdown, stillness check), records N seconds of device time to BVH (io/SuitSession.h,
// io/SuitRecorder.h: OUT.bvh, OUT.bvh.suitlog, OUT.bvh.recording.json), stops and prints a summary, with a
// progress line about once a second. `--device emulator` plays the normal demo gait on the software suit.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <thread>

#include "app/cli/Cli.h"
#include "app/cli/Translate.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "io/JsonText.h"
#include "io/SuitDemoTrack.h"
#include "io/SuitRawLog.h"
#include "io/SuitSession.h"

namespace kinema::cli {
namespace {

namespace is = io::suit;
constexpr auto kPoll = std::chrono::milliseconds(20);
constexpr auto kProgressEvery = std::chrono::seconds(1);
constexpr double kStandingMarginSeconds = 1.0;  // the demo suit stands still this much longer than asked
constexpr char kReplayPrefix[] = "replay:";

std::string rangesText(const nlohmann::json& ranges) {
    std::size_t frames = 0;
    for (const auto& r : ranges) frames += r[1].get<std::size_t>() - r[0].get<std::size_t>() + 1;
    return std::to_string(frames);
}

/// A progress line before the calibration: the session's state and its message ("calibrating: Hold ...").
std::string stateLine(is::SessionState state, const std::string& message) {
    switch (state) {
        case is::SessionState::Idle:
            return format(translate("kinema::cli", "idle: %1"), {message});
        case is::SessionState::Connecting:
            return format(translate("kinema::cli", "connecting: %1"), {message});
        case is::SessionState::Streaming:
            return format(translate("kinema::cli", "streaming: %1"), {message});
        case is::SessionState::Calibrating:
            return format(translate("kinema::cli", "calibrating: %1"), {message});
        case is::SessionState::Calibrated:
            return format(translate("kinema::cli", "calibrated: %1"), {message});
        case is::SessionState::Recording:
            return format(translate("kinema::cli", "recording: %1"), {message});
        case is::SessionState::Disconnected:
            return format(translate("kinema::cli", "disconnected: %1"), {message});
        case is::SessionState::Ended:
            return format(translate("kinema::cli", "ended: %1"), {message});
        case is::SessionState::Stopped:
            return format(translate("kinema::cli", "stopped: %1"), {message});
    }
    return std::string(toString(state)) + ": " + message;
}

}  // namespace

void addRecordCommand(CLI::App& app, Commands& commands) {
    struct Options {
        std::string device, output, pose = "npose";
        double seconds = 0, height = 175.0, calibrationSeconds = 2.0, countdown = -1;
        int rate = 120;
        bool fast = false;
        double thigh = 0, shank = 0, upperArm = 0, forearm = 0, foot = 0;  // measured, cm; 0: from the height
    };
    auto o = std::make_shared<Options>();
    CLI::App* sub = app.add_subcommand("record", "Calibrate an inertial suit and record it to a BVH file");
    sub->add_option("--device", o->device, "A suit's serial number (kinema devices), emulator, or replay:LOG.suitlog")
        ->required();
    sub->add_option("-o,--output", o->output, "BVH file to write (with .suitlog and .recording.json beside it)")->required();
    sub->add_option("--seconds", o->seconds, "Seconds to record (device time) after the calibration")
        ->required()
        ->check(CLI::Range(0.01, 86400.0));
    sub->add_option("--height", o->height, "Subject's height in cm (sizes the suit skeleton)")->check(CLI::Range(50.0, 250.0));
    const std::pair<const char*, double*> lengths[] = {{"--thigh", &o->thigh},       {"--shank", &o->shank},
                                                       {"--upper-arm", &o->upperArm}, {"--forearm", &o->forearm},
                                                       {"--foot", &o->foot}};
    for (const auto& [name, value] : lengths)
        sub->add_option(name, *value, std::string("Measured ") + (name + 2) +
                                          " length in cm (replaces the one the height gives)")
            ->check(CLI::Range(5.0, 100.0));
    sub->add_option("--pose", o->pose, "Calibration pose: npose or tpose");
    sub->add_option("--calibration-seconds", o->calibrationSeconds, "Seconds of standing still to calibrate on")
        ->check(CLI::Range(0.1, 60.0));
    sub->add_option("--countdown", o->countdown, "Seconds before collecting (default 3 for a suit, 0 otherwise)")
        ->check(CLI::Range(0.0, 60.0));
    sub->add_option("--rate", o->rate, "Frames per second asked of the suit")->check(CLI::Range(1, 1000));
    sub->add_flag("--fast", o->fast, "Emulator and replay: as fast as the frames can be taken, not in real time");
    commands.actions.emplace_back(sub, [o](std::ostream& out, std::ostream& err) {
        const auto pose = core::suit::calibrationPoseFromString(o->pose);
        if (!pose) {
            err << "kinema record: "
                << format(translate("kinema::cli", "--pose must be npose or tpose, not \"%1\""), {o->pose})
                << "\n";
            return kExitUsage;
        }
        const bool emulator = o->device == "emulator";
        const bool replay = o->device.rfind(kReplayPrefix, 0) == 0;
        const double countdown = o->countdown >= 0 ? o->countdown : (emulator || replay ? 0.0 : 3.0);
        if (o->fast && !emulator && !replay) {
            err << "kinema record: "
                << translate("kinema::cli",
                             "--fast is for --device emulator or replay:LOG; a suit streams in real time")
                << "\n";
            return kExitUsage;
        }
        is::SessionOptions options;
        options.heightCm = o->height;
        const auto measured = [](double cm) { return cm > 0 ? std::optional<double>(cm) : std::nullopt; };
        options.lengths = {measured(o->thigh), measured(o->shank), measured(o->upperArm), measured(o->forearm),
                           measured(o->foot)};
        options.acquisition.rateHz = o->rate;
        options.acquisition.waitWhenFull = o->fast;
        options.deviceKind = emulator ? "emulator" : replay ? "replay" : "hid";
        is::SuitAcquisition::Opener opener;
        if (emulator) {
            core::suit::MountingOptions mounting;
            mounting.calibrationSeconds = countdown + o->calibrationSeconds + kStandingMarginSeconds;
            mounting.pose = *pose;
            auto track = std::make_shared<core::suit::SensorTrack>(is::demoSensorTrack(mounting));
            core::suit::EmulatorOptions eo;
            eo.rateHz = o->rate;
            const bool realTime = !o->fast;
            opener = [track, eo, realTime] { return is::openEmulatedSuit(core::suit::SuitEmulator(*track, eo), realTime); };
        } else if (replay) {
            const std::string log = o->device.substr(std::strlen(kReplayPrefix));
            for (const std::string& w : is::readSuitRawLog(log).warnings)
                err << "kinema record: " << translate("kinema::cli", "warning: ") << w << "\n";
            auto first = std::make_shared<std::unique_ptr<is::SuitTransport>>(is::openReplay(log, !o->fast));
            opener = [first] { return std::move(*first); };  // a log plays once
        } else {
            std::string why;
            auto first = std::make_shared<std::unique_ptr<is::SuitTransport>>(is::openHidSuit(o->device, &why));
            if (!*first) {
                err << "kinema record: "
                    << (why.empty() ? format(translate("kinema::cli",
                                                       "no suit %1 is connected; 'kinema devices' lists "
                                                       "the suits, '--device emulator' records from the "
                                                       "software suit"),
                                             {o->device})
                                    : format(translate("kinema::cli",
                                                       "no suit %1 is connected (%2); 'kinema devices' "
                                                       "lists the suits, '--device emulator' records from "
                                                       "the software suit"),
                                             {o->device, why}))
                    << "\n";
                return kExitBadInput;
            }
            const std::string serial = o->device;
            opener = [first, serial]() -> std::unique_ptr<is::SuitTransport> {
                if (*first) return std::move(*first);
                return is::openHidSuit(serial);  // after an unplug: the same suit again
            };
        }
        const auto frames = static_cast<std::uint64_t>(std::llround(o->seconds * o->rate));
        is::SuitSession session(std::move(opener), options);
        session.calibrate({*pose, o->calibrationSeconds, countdown, 3.0});
        session.startRecording({o->output, frames});
        session.start();
        const std::string poseName(core::suit::toString(*pose));  // an id: n-pose, t-pose
        out << (countdown > 0
                    ? format(
                          translate("kinema::cli",
                                    "calibrating: stand still in the %1 for %2 s after a countdown of %3 s"),
                          {poseName, numberText(o->calibrationSeconds),
                           std::to_string(static_cast<int>(countdown))})
                    : format(translate("kinema::cli", "calibrating: stand still in the %1 for %2 s"),
                             {poseName, numberText(o->calibrationSeconds)}))
            << "\n";
        auto nextProgress = std::chrono::steady_clock::now() + kProgressEvery;
        std::string lastMessage;
        is::SessionStatus st;
        for (;;) {
            std::this_thread::sleep_for(kPoll);
            st = session.status();
            if (st.recordingsFinished > 0 || !st.error.empty() || st.state == is::SessionState::Ended) break;
            if (std::chrono::steady_clock::now() < nextProgress) continue;
            nextProgress += kProgressEvery;
            const is::AcquisitionCounters c = session.counters();
            const std::string line =
                st.calibrated ? format(translate("kinema::cli", "recording %1 s, %2 frames, %3 Hz, lost %4"),
                                       {fixedText(static_cast<double>(st.recordedFrames) / o->rate, 1),
                                        std::to_string(st.recordedFrames), fixedText(c.rateHz, 1),
                                        std::to_string(c.lostFrames)})
                              : stateLine(st.state, st.message);
            if (line != lastMessage) out << line << "\n" << std::flush;
            lastMessage = line;
        }
        session.stop();
        st = session.status();
        if (!st.error.empty()) {
            err << "kinema record: " << st.error << "\n";
            return kExitBadInput;
        }
        if (!st.calibrated) {
            err << "kinema record: "
                << format(
                       translate("kinema::cli", "the suit was never calibrated (%1); nothing was recorded"),
                       {st.message})
                << "\n";
            return kExitBadInput;
        }
        const std::string metaPath = o->output + ".recording.json";
        const nlohmann::json meta = io::parseJsonText(io::readWholeFile(metaPath), metaPath);
        const nlohmann::json& c = meta["counters"];
        const auto rows = meta["frames"].get<std::uint64_t>();
        const std::string serial = meta["device"]["serial"].get<std::string>();
        // Two patterns: the sentence takes more arguments than one pattern holds (%1 to %9).
        const std::string quality =
            format(translate("kinema::cli",
                             "%1 interpolated, %2 held, %3 incomplete; lost frames %4, CRC errors %5, "
                             "reconnects %6"),
                   {rangesText(meta["flagged"]["interpolated"]), rangesText(meta["flagged"]["held"]),
                    rangesText(meta["flagged"]["incomplete"]), c["lost_frames"].dump(),
                    c["crc_errors"].dump(), c["reconnects"].dump()});
        out << format(translate("kinema::cli", "recorded %1: %2 frames (%3 s at %4 Hz) from %5; %6"),
                      {o->output, std::to_string(rows), numberText(static_cast<double>(rows) / o->rate),
                       std::to_string(o->rate), serial.empty() ? o->device : serial, quality})
            << "\n"
            << format(translate("kinema::cli", "raw log %1, metadata %2"), {o->output + ".suitlog", metaPath})
            << "\n";
        if (rows < frames)
            out << format(translate("kinema::cli", "the stream ended after %1 of the %2 frames asked for"),
                          {std::to_string(rows), std::to_string(frames)})
                << "\n";
        return kExitOk;
    });
}

}  // namespace kinema::cli
