#pragma once
// A real virtual HID device for the software suit, through Linux's uhid (/dev/uhid): UHID_CREATE2 on the
// USB bus with VID:PID 1209:5EED, the suit's serial number and a report descriptor of the vendor usage page
// 0xFF00 (input reports 0x01 and 0x02, feature reports 0x10..0x15, 63 bytes each after the ID), so that
// hidraw, hidapi and `kinema devices` see it as a suit. `kinema emulate --uhid` plays an emulator on it in
// real time. Only input reports are played: feature requests are not answered (the kernel gives up on them
// after its timeout, which the acquisition reports as a stalled feature and carries on), since answering
// needs a second, concurrent reader of /dev/uhid.

#include <functional>

#include "core/SuitEmulator.h"

namespace kinema::io::suit {

/// True when /dev/uhid exists (it needs the uhid kernel module and, usually, root).
bool uhidAvailable();

/// Creates the device, plays `emulator` on it in real time for `seconds` (or until `keepGoing` returns
/// false, asked about every millisecond), then destroys it. Returns the input reports written. Throws
/// kinema::IoError when /dev/uhid cannot be opened or written.
std::uint64_t runUhidSuit(core::suit::SuitEmulator emulator, double seconds,
                          const std::function<bool()>& keepGoing = {});

}  // namespace kinema::io::suit
