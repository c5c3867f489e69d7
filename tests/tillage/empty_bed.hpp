#pragma once
// A quick yrd-loam bed without particles and with a fixed dt = 1e-4 s: the
// plan_* checks of the virtual tests need only its size, preset and dt.
#include "biotill/tillage/soil_bin.hpp"

namespace biotill::tillage::test {

inline SoilBed empty_bed(double length, double width, double depth) {
  SoilBed b;
  b.preset = soil_preset("yrd-loam", Scale::quick);
  b.size = BinSize{length, width, depth};
  b.dt = 1e-4;
  return b;
}

}  // namespace biotill::tillage::test
