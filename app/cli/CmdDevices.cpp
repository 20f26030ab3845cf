// kinema devices [--json]: the inertial suits connected over USB HID (docs/suit-protocol.md, "Transport").

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/Cli.h"
#include "app/cli/Translate.h"
#include "io/SuitTransport.h"

namespace kinema::cli {
namespace {

using Json = nlohmann::ordered_json;

/// The hint of the JSON's "message" (English, as all of the JSON; the text output says it translated).
constexpr const char* kNoSuitHint =
    "Without a suit, 'kinema record --device emulator' records from the software suit.";

std::string hex4(unsigned v) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%04X", v & 0xFFFFu);
    return buf;
}

std::string productName(const io::suit::SuitDeviceInfo& s) {
    if (s.manufacturer.empty()) return s.product;
    if (s.product.empty()) return s.manufacturer;
    return s.manufacturer + " " + s.product;
}

}  // namespace

void addDevicesCommand(CLI::App& app, Commands& commands) {
    auto json = std::make_shared<bool>(false);
    CLI::App* sub = app.add_subcommand(
        "devices", "List the inertial suits connected over USB (HID 1209:5EED, vendor usage page 0xFF00)");
    sub->add_flag("--json", *json, "Print the list as JSON");
    commands.actions.emplace_back(sub, [json](std::ostream& out, std::ostream&) {
        std::string why;
        const std::vector<io::suit::SuitDeviceInfo> suits = io::suit::enumerateHidSuits(&why);
        if (*json) {
            Json j;
            j["suits"] = Json::array();
            for (const io::suit::SuitDeviceInfo& s : suits)
                j["suits"].push_back({{"serial", s.serial},
                                      {"manufacturer", s.manufacturer},
                                      {"product", s.product},
                                      {"path", s.path},
                                      {"vendor_id", s.vendorId},
                                      {"product_id", s.productId},
                                      {"usage_page", s.usagePage},
                                      {"usage", s.usage},
                                      {"release", s.releaseNumber},
                                      {"interface", s.interfaceNumber}});
            if (suits.empty()) j["message"] = why + " " + kNoSuitHint;
            out << j.dump(2) << "\n";
            return kExitOk;
        }
        if (suits.empty()) {
            out << why << "\n"
                << translate(
                       "kinema::cli",
                       "Without a suit, 'kinema record --device emulator' records from the software suit.")
                << "\n";
            return kExitOk;
        }
        const std::string count = std::to_string(suits.size());
        out << (suits.size() == 1 ? format(translate("kinema::cli", "%1 suit connected:"), {count})
                                  : format(translate("kinema::cli", "%1 suits connected:"), {count}))
            << "\n";
        out << padded(translate("kinema::cli::CmdDevices", "serial"), 18) << " "
            << padded(translate("kinema::cli::CmdDevices", "product"), 30) << " "
            << padded(translate("kinema::cli::CmdDevices", "path"), 16) << " "
            << translate("kinema::cli::CmdDevices", "usage page:usage") << "\n";
        char line[512];
        for (const io::suit::SuitDeviceInfo& s : suits) {
            std::snprintf(line, sizeof line, "%-18s %-30s %-16s 0x%s:0x%02X (USB %s:%s)\n", s.serial.c_str(),
                          productName(s).c_str(), s.path.c_str(), hex4(s.usagePage).c_str(), s.usage,
                          hex4(s.vendorId).c_str(), hex4(s.productId).c_str());
            out << line;
        }
        out << translate("kinema::cli",
                         "Record from one with 'kinema record --device SERIAL'. Opening it needs read and "
                         "write access "
                         "to its /dev/hidraw node (resources/udev/70-kinema-suit.rules).")
            << "\n";
        return kExitOk;
    });
}

}  // namespace kinema::cli
