// Type 8, DAC 1 "Meteorological and Hydrographic data": FID 31 (IMO SN.1/Circ.289) and its older
// form FID 11 (IMO SN/Circ.236). Internal to the AIS decoder (ais_message.cpp).
#pragma once

#include <cstddef>

#include "voyage/ais_bits.hpp"
#include "voyage/field_sink.hpp"

namespace voyage {

// Emits the application fields of a met/hydro payload starting at bit `start` (just after the
// DAC and FID), with gpsd's names and scaled units; "not available" and reserved codes are null.
// Returns false and emits nothing when `fid` is not 11 or 31 or the payload is too short for it.
bool emit_met_hydro(const AisBits& bits, std::size_t start, int fid, FieldSink& sink);

}  // namespace voyage
