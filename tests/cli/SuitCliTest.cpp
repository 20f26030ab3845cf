// The suit commands as a user runs them: `kinema devices` (the listing itself over a suit is tested with a
// fake hidraw node in tests/hid/; here the machine's own udev is asked, and these machines have no suit).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "io/SuitTransport.h"
#include "support/CliRun.h"

namespace {

using kinema::test::CliRun;
CliRun run(const std::vector<std::string>& args) { return kinema::test::runKinema(args); }

TEST(SuitCli, DevicesWithoutASuitSaysSoAndPointsToTheEmulator) {
    const auto suits = kinema::io::suit::enumerateHidSuits();
    const CliRun r = run({"devices"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    if (suits.empty()) {
        EXPECT_NE(r.out.find("No suit"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("1209:5EED"), std::string::npos) << "says what it looked for: " << r.out;
        EXPECT_NE(r.out.find("--device emulator"), std::string::npos) << r.out;
    } else {  // a real suit on this machine: it is listed instead
        for (const auto& s : suits) {
            EXPECT_NE(r.out.find(s.serial), std::string::npos) << r.out;
            EXPECT_NE(r.out.find(s.path), std::string::npos) << r.out;
        }
    }
}

TEST(SuitCli, DevicesJsonListsTheSameSuits) {
    const auto suits = kinema::io::suit::enumerateHidSuits();
    const CliRun r = run({"devices", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.at("suits").is_array()) << r.out;
    ASSERT_EQ(j["suits"].size(), suits.size()) << r.out;
    for (std::size_t i = 0; i < suits.size(); ++i) {
        EXPECT_EQ(j["suits"][i].at("serial"), suits[i].serial);
        EXPECT_EQ(j["suits"][i].at("path"), suits[i].path);
        EXPECT_EQ(j["suits"][i].at("usage_page"), 0xFF00);
    }
    if (suits.empty()) {
        EXPECT_NE(j.at("message").get<std::string>().find("--device emulator"), std::string::npos) << r.out;
    } else {
        EXPECT_FALSE(j.contains("message")) << r.out;
    }
}

TEST(SuitCli, DevicesHasHelpAndRefusesUnknownOptions) {
    const CliRun help = run({"devices", "--help"});
    EXPECT_EQ(help.code, 0);
    EXPECT_NE(help.out.find("Usage:"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("--json"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("1209:5EED"), std::string::npos) << help.out;

    const CliRun top = run({"--help"});
    EXPECT_NE(top.out.find("devices"), std::string::npos) << top.out;
    EXPECT_TRUE(kinema::cli::isCliCommand("devices"));

    const CliRun bad = run({"devices", "--serial", "X"});
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("kinema devices --help"), std::string::npos) << bad.err;
}

}  // namespace
