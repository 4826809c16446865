// Encoder options as text, the way the CLI and the Python module take them: tolerances
// ("0.5%" of the diagonal, or an absolute "0.002"), wavelet, sampling and feature-angle
// names. Every parser throws Error(Usage) naming the option as the caller spells it
// ("--eps1" on the command line, "eps1" in Python), so both front ends give one message.
#pragma once

#include <mrmesh/encoder.h>

#include <string>

namespace mrmesh {

enum class SamplingStrategy; // codec/encode/remesh/resampling/Resampling.h

// Anything but a finite non-negative number with an optional '%' is refused.
Tolerance parseTolerance(const std::string& text, const std::string& optionName);

Wavelet parseWavelet(const std::string& text, const std::string& optionName); // lifted, lazy
// hybrid, param (parametric), geom (geometric)
Sampling parseSampling(const std::string& text, const std::string& optionName);
// --knots: "fit" (true) or "interpolate" (false).
bool parseKnotFitting(const std::string& text, const std::string& optionName);
// Degrees in (0, 180), or "off" (0).
double parseFeatureAngle(const std::string& text, const std::string& optionName);

const char* waveletName(Wavelet wavelet);    // "lifted", "lazy"
const char* samplingName(Sampling sampling); // "hybrid", "param", "geom"

// The remesher's own names.
SamplingStrategy samplingStrategy(Sampling sampling);
double featureAngleRadians(double degrees); // 0 stays 0 (off)

} // namespace mrmesh
