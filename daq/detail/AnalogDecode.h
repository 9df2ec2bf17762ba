#pragma once
// Internal to flutter_daq: an SR_DF_ANALOG packet's samples as doubles. libsigrok's own
// sr_analog_to_float converts to float (24-bit mantissa) and, in 0.5.2, mishandles scaled or
// byte-swapped float data; this decodes every encoding a driver can send (signed/unsigned
// integers of 1, 2, 4 or 8 bytes, IEEE floats of 4 or 8 bytes, either byte order) and applies
// the packet's rational scale and offset in double: value = raw * scale + offset.
// Packets with several channels are interleaved frame by frame (libsigrok's convention):
// out[i * channels + c].
#include <libsigrok/libsigrok.h>

#include <string>
#include <vector>

namespace flutter::daq::detail {

// Replaces out with num_samples * channels values; throws SigrokError for an encoding it
// cannot read (unit size other than 1, 2, 4, 8; a float of 1 or 2 bytes).
void decodeAnalog(const sr_datafeed_analog& analog, std::vector<double>& out);

// The unit the packet's meaning reports, as FlutterLab writes units ("V", "A", "Ohm", ...).
std::string unitOf(const sr_datafeed_analog& analog);

}  // namespace flutter::daq::detail
