// `kinema devices` with a suit plugged in: the fake hidraw node of FakeHidraw.h stands in for the suit (the
// command without a suit is tested in tests/cli/SuitCliTest.cpp).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/SuitProtocol.h"
#include "hid/FakeHidraw.h"
#include "support/CliRun.h"

namespace {

using kinema::test::hid::FakeHidraw;

kinema::test::hid::FakeHidrawNode suitNode(const std::string& serial) {
    kinema::test::hid::FakeHidrawNode n;
    n.vendorId = kinema::core::suit::kVendorId;
    n.productId = kinema::core::suit::kProductId;
    n.serial = serial;
    n.manufacturer = "Kinema";
    n.product = "Inertial Suit 17";
    // Usage Page (0xFF00), Usage (0x01), Collection (Application), End Collection.
    n.reportDescriptor = {0x06, 0x00, 0xFF, 0x09, 0x01, 0xA1, 0x01, 0xC0};
    return n;
}

class HidDevicesCli : public ::testing::Test {
protected:
    void SetUp() override { FakeHidraw::reset(); }
    void TearDown() override { FakeHidraw::reset(); }
};

TEST_F(HidDevicesCli, ListsEverySuitWithSerialProductPathAndUsagePage) {
    const std::string first = FakeHidraw::plug(suitNode("KSUIT-0001"));
    const std::string second = FakeHidraw::plug(suitNode("KSUIT-0002"));
    const kinema::test::CliRun r = kinema::test::runKinema({"devices"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("2 suits connected"), std::string::npos) << r.out;
    for (const auto& [serial, path] : {std::pair{"KSUIT-0001", first}, std::pair{"KSUIT-0002", second}}) {
        const auto line = r.out.find(serial);
        ASSERT_NE(line, std::string::npos) << r.out;
        const std::string row = r.out.substr(line, r.out.find('\n', line) - line);
        EXPECT_NE(row.find("Kinema Inertial Suit 17"), std::string::npos) << row;
        EXPECT_NE(row.find(path + " "), std::string::npos) << row;
        EXPECT_NE(row.find("0xFF00:0x01"), std::string::npos) << row;
    }
    EXPECT_EQ(r.out.find("No suit"), std::string::npos) << r.out;
}

TEST_F(HidDevicesCli, JsonListsTheSuit) {
    const std::string path = FakeHidraw::plug(suitNode("KSUIT-0003"));
    const kinema::test::CliRun r = kinema::test::runKinema({"devices", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j.at("suits").size(), 1u) << r.out;
    const nlohmann::json& s = j["suits"][0];
    EXPECT_EQ(s.at("serial"), "KSUIT-0003");
    EXPECT_EQ(s.at("product"), "Inertial Suit 17");
    EXPECT_EQ(s.at("manufacturer"), "Kinema");
    EXPECT_EQ(s.at("path"), path);
    EXPECT_EQ(s.at("vendor_id"), 0x1209);
    EXPECT_EQ(s.at("product_id"), 0x5EED);
    EXPECT_EQ(s.at("usage_page"), 0xFF00);
    EXPECT_EQ(s.at("usage"), 0x01);
    EXPECT_FALSE(j.contains("message"));

    FakeHidraw::unplug(path);
    const nlohmann::json none = nlohmann::json::parse(kinema::test::runKinema({"devices", "--json"}).out);
    EXPECT_TRUE(none.at("suits").empty());
    EXPECT_NE(none.at("message").get<std::string>().find("No suit"), std::string::npos);
}

}  // namespace
