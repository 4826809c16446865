#include "api/OptionText.h"

#include "codec/encode/remesh/resampling/Resampling.h"
#include "mesh/Error.h"

#include <charconv>
#include <cmath>
#include <numbers>

namespace mrmesh {

Tolerance parseTolerance(const std::string& text, const std::string& optionName) {
    Tolerance t;
    std::string number = text;
    if (!number.empty() && number.back() == '%') {
        t.relative = true;
        number.pop_back();
    }
    const char* end = number.data() + number.size();
    auto [ptr, ec] = std::from_chars(number.data(), end, t.value);
    if (number.empty() || ec != std::errc() || ptr != end || !std::isfinite(t.value) || t.value < 0)
        throw Error(ErrorKind::Usage,
                    optionName + ": '" + text +
                        "' is not a length (a non-negative number, or a percentage like 0.5%)");
    return t;
}

Wavelet parseWavelet(const std::string& text, const std::string& optionName) {
    if (text == "lifted") return Wavelet::Lifted;
    if (text == "lazy") return Wavelet::Lazy;
    throw Error(ErrorKind::Usage, optionName + ": '" + text + "' is not lifted or lazy");
}

Sampling parseSampling(const std::string& text, const std::string& optionName) {
    if (text == "hybrid") return Sampling::Hybrid;
    if (text == "param" || text == "parametric") return Sampling::Parametric;
    if (text == "geom" || text == "geometric") return Sampling::Geometric;
    throw Error(ErrorKind::Usage, optionName + ": '" + text + "' is not hybrid, param or geom");
}

bool parseKnotFitting(const std::string& text, const std::string& optionName) {
    if (text == "fit") return true;
    if (text == "interpolate") return false;
    throw Error(ErrorKind::Usage, optionName + ": '" + text + "' is not fit or interpolate");
}

double parseFeatureAngle(const std::string& text, const std::string& optionName) {
    if (text == "off") return 0;
    double degrees = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), degrees);
    if (ec != std::errc() || end != text.data() + text.size() || !(degrees > 0 && degrees < 180))
        throw Error(ErrorKind::Usage,
                    optionName + ": '" + text + "' is not 'off' or a number of degrees in (0, 180)");
    return degrees;
}

const char* waveletName(Wavelet wavelet) {
    return wavelet == Wavelet::Lazy ? "lazy" : "lifted";
}

const char* samplingName(Sampling sampling) {
    switch (sampling) {
    case Sampling::Parametric:
        return "param";
    case Sampling::Geometric:
        return "geom";
    case Sampling::Hybrid:
        break;
    }
    return "hybrid";
}

SamplingStrategy samplingStrategy(Sampling sampling) {
    switch (sampling) {
    case Sampling::Parametric:
        return SamplingStrategy::Parametric;
    case Sampling::Geometric:
        return SamplingStrategy::Geometric;
    case Sampling::Hybrid:
        break;
    }
    return SamplingStrategy::Hybrid;
}

double featureAngleRadians(double degrees) {
    return degrees * std::numbers::pi / 180;
}

} // namespace mrmesh
