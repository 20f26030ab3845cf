// kinema emulate FILE.bvh -o LOG.suitlog [--rate HZ] [--loss P] [--noise DEG] [--seconds N] [--seed S]
//                                       [--calibration-seconds S] | --uhid
// The software suit worn by the capture's subject (core/SuitTrack.h, core/SuitEmulator.h): its byte stream
// written as a raw report log (replay it with `kinema record --device replay:LOG`), or played in real time
// on a virtual HID device where /dev/uhid exists.

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>

#include "app/cli/Cli.h"
#include "app/cli/Translate.h"
#include "core/SuitTrack.h"
#include "io/Bvh.h"
#include "io/SuitRawLog.h"
#include "io/SuitUhid.h"

namespace kinema::cli {

void addEmulateCommand(CLI::App& app, Commands& commands) {
    struct Options {
        std::string input, output;
        int rate = core::suit::kEmulatorDefaultRateHz;
        double loss = 0, noise = 0, seconds = 0, calibrationSeconds = 3.0;
        std::uint64_t seed = 1;
        bool uhid = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* sub = app.add_subcommand("emulate", "Write the byte stream of a software suit worn by a capture's subject");
    sub->add_option("FILE", o->input, "BVH capture the suit plays")->required()->check(CLI::ExistingFile);
    sub->add_option("-o,--output", o->output, "Raw report log to write (.suitlog)");
    sub->add_option("--rate", o->rate, "Frames per second")->check(CLI::Range(1, core::suit::kEmulatorMaxRateHz));
    sub->add_option("--loss", o->loss, "Probability that a chunk is lost")->check(CLI::Range(0.0, 1.0));
    sub->add_option("--noise", o->noise, "Orientation noise, degrees (standard deviation)")->check(CLI::Range(0.0, 90.0));
    sub->add_option("--seconds", o->seconds, "Length of the stream (default: the standing still and the capture, once)")
        ->check(CLI::Range(0.001, 86400.0));
    sub->add_option("--seed", o->seed, "Seeds the mounting offsets, the heading and the impairments");
    sub->add_option("--calibration-seconds", o->calibrationSeconds, "Standing still in the N-pose before the capture")
        ->check(CLI::Range(0.0, 600.0));
    sub->add_flag("--uhid", o->uhid, "Play it in real time on a virtual HID device (/dev/uhid) instead of writing a log");
    commands.actions.emplace_back(sub, [o, sub](std::ostream& out, std::ostream& err) {
        if (o->uhid == !o->output.empty()) {
            err << "kinema emulate: " << translate("kinema::cli", "give either -o LOG.suitlog or --uhid")
                << "\n"
                << sub->help();
            return kExitUsage;
        }
        if (o->uhid && !io::suit::uhidAvailable()) {
            err << "kinema emulate: "
                << translate("kinema::cli",
                             "--uhid needs /dev/uhid (the uhid kernel module, usually root), which this "
                             "system does not have; write a log with -o LOG.suitlog instead")
                << "\n";
            return kExitBadInput;
        }
        const io::BvhDocument doc = io::readBvhFile(o->input);
        core::suit::MountingOptions mounting;
        mounting.seed = o->seed;
        mounting.calibrationSeconds = o->calibrationSeconds;
        core::suit::TrackTruth truth;
        core::suit::SensorTrack track = core::suit::sensorTrackFromMotion(doc.skeleton, doc.motion, mounting, &truth);
        const double trackSeconds = static_cast<double>(track.frames.size()) * track.frameTimeSeconds;
        const double seconds = o->seconds > 0 ? o->seconds : trackSeconds;
        core::suit::EmulatorOptions eo;
        eo.rateHz = o->rate;
        eo.impairments.chunkLoss = o->loss;
        eo.impairments.noiseDeg = o->noise;
        eo.impairments.seed = o->seed;
        core::suit::SuitEmulator emulator(std::move(track), eo);
        if (o->uhid) {
            out << format(
                       translate("kinema::cli",
                                 "playing %1 on a virtual suit (/dev/uhid, 1209:5EED, serial %2) for %3 s"),
                       {o->input, eo.serial, numberText(seconds)})
                << "\n";
            const std::uint64_t n = io::suit::runUhidSuit(std::move(emulator), seconds);
            out << format(translate("kinema::cli", "sent %1 reports"), {std::to_string(n)}) << "\n";
            return kExitOk;
        }
        // The log a host would have written: DEVICE_INFO at connection, then every report at its device time.
        std::vector<io::suit::RawReport> reports;
        io::suit::RawReport info;
        if (emulator.getFeature(static_cast<std::uint8_t>(core::suit::ReportId::DeviceInfo), info.bytes) > 0)
            reports.push_back(info);
        const auto endUs = static_cast<std::uint64_t>(std::llround(seconds * 1e6));
        const auto stepUs = static_cast<std::uint64_t>(std::max(1.0, std::floor(1e6 / o->rate)));
        std::vector<core::suit::Report> due;
        for (std::uint64_t t = 0; t <= endUs; t += stepUs) {
            due.clear();
            const bool connected = emulator.poll(t, due);
            for (const core::suit::Report& r : due) reports.push_back({t, r});
            if (!connected) break;
        }
        io::suit::writeSuitRawLogFile(o->output, reports);
        const core::suit::EmulatorCounters& c = emulator.counters();
        out << format(translate("kinema::cli",
                                "wrote %1: %2 reports, %3 frames (%4 s at %5 Hz: %6 frames standing "
                                "still, then %7 of %8), %9 chunks lost"),
                      {o->output, std::to_string(reports.size()), std::to_string(c.framesSent),
                       numberText(seconds), std::to_string(o->rate), std::to_string(truth.calibrationFrames),
                       std::to_string(truth.captureFrames), o->input, std::to_string(c.chunksLost)})
            << "\n"
            << format(translate("kinema::cli",
                                "replay it with: kinema record --device replay:%1 -o OUT.bvh --seconds N"),
                      {o->output})
            << "\n";
        return kExitOk;
    });
}

}  // namespace kinema::cli
