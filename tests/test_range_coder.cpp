// The binary range coder of spec/FORMAT.md §14 (format/RangeEncoder.h, RangeDecoder.h):
// exact round trips, a code length measured against the models' own probabilities, the
// flush's dropped zeros, and the decoder's behaviour on bytes no encoder wrote.
#include "format/AdaptiveBit.h"
#include "format/RangeDecoder.h"
#include "format/RangeEncoder.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace mrmesh::format;

namespace {

struct Symbol {
    int context; // -1: bypass
    int bit;
};

// Bits from a few sources of different skew, interleaved the way a coefficient coder mixes
// significance, magnitude and sign bits.
std::vector<Symbol> mixedSymbols(std::uint32_t seed, std::size_t count) {
    std::mt19937 rng(seed);
    const double oneProbability[] = {0.02, 0.3, 0.5, 0.9, 0.999};
    std::uniform_int_distribution<int> pick(-1, 4);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Symbol> symbols(count);
    for (Symbol& s : symbols) {
        s.context = pick(rng);
        s.bit = u(rng) < (s.context < 0 ? 0.5 : oneProbability[s.context]);
    }
    return symbols;
}

std::vector<std::uint8_t> encode(const std::vector<Symbol>& symbols, double* idealBits = nullptr) {
    RangeEncoder encoder;
    AdaptiveBit models[5];
    double bits = 0;
    for (const Symbol& s : symbols) {
        if (s.context < 0) {
            encoder.bypass(s.bit);
            bits += 1;
        } else {
            const double p0 = models[s.context].zeroProbability / 65536.0;
            bits -= std::log2(s.bit ? 1 - p0 : p0);
            encoder.bit(models[s.context], s.bit);
        }
    }
    if (idealBits) *idealBits = bits;
    return encoder.finish();
}

// Decodes symbols.size() symbols with the same context sequence; true when every bit matches.
bool decodesTo(const std::vector<std::uint8_t>& bytes, const std::vector<Symbol>& symbols,
               RangeDecoder* after = nullptr) {
    RangeDecoder decoder(bytes.data(), bytes.size());
    AdaptiveBit models[5];
    bool same = true;
    for (const Symbol& s : symbols) {
        const int b = s.context < 0 ? decoder.bypass() : decoder.bit(models[s.context]);
        same = same && b == s.bit;
    }
    if (after) *after = decoder;
    return same;
}

} // namespace

TEST_CASE("rangeCoderRoundTripsMixedContexts") {
    for (std::uint32_t seed = 1; seed <= 40; ++seed) {
        const std::vector<Symbol> symbols = mixedSymbols(seed, seed * 997);
        const std::vector<std::uint8_t> bytes = encode(symbols);
        RangeDecoder decoder(nullptr, 0);
        CHECK(decodesTo(bytes, symbols, &decoder));
        CHECK(decoder.valid());
        CHECK(decoder.consumedExactly());
    }
}

TEST_CASE("rangeCoderCostsTheModelsCodeLengthPlusAtMostFourBytes") {
    // The ideal length is the sum of -log2 of the probability the models gave each bit; the
    // range coder's rounding of the interval costs a fraction of a percent on top.
    for (std::uint32_t seed : {7u, 8u, 9u}) {
        const std::vector<Symbol> symbols = mixedSymbols(seed, 200000);
        double ideal = 0;
        const std::vector<std::uint8_t> bytes = encode(symbols, &ideal);
        CHECK(double(bytes.size()) <= ideal / 8 * 1.002 + 4);
        CHECK(double(bytes.size()) >= ideal / 8 * 0.99);
    }
}

TEST_CASE("rangeCoderEncodesNoSymbolsAsZeroBytes") {
    RangeEncoder encoder;
    CHECK(encoder.finish().empty());
    RangeDecoder decoder(nullptr, 0);
    CHECK(decoder.valid());
    CHECK(decoder.consumedExactly());
}

TEST_CASE("rangeCoderDropsTheZerosTheDecoderReadsPastTheEnd") {
    // A run of likely zeros keeps the interval's low end at 0, so the whole stream is zeros:
    // only those the decoder would otherwise read more than four bytes past the end are kept.
    std::vector<Symbol> zeros(5000, Symbol{0, 0});
    const std::vector<std::uint8_t> zeroBytes = encode(zeros);
    for (std::uint8_t b : zeroBytes) CHECK(b == 0);
    RangeDecoder decodedZeros(nullptr, 0);
    CHECK(decodesTo(zeroBytes, zeros, &decodedZeros));
    CHECK(decodedZeros.consumedExactly());
    CHECK(decodedZeros.position() == zeroBytes.size() + 4);
    std::vector<Symbol> few(3, Symbol{0, 0});
    CHECK(encode(few).empty());
    for (std::uint32_t seed = 1; seed <= 200; ++seed) {
        const std::vector<Symbol> symbols = mixedSymbols(seed, 1 + seed % 37);
        const std::vector<std::uint8_t> bytes = encode(symbols);
        CHECK(bytes.size() <= 1 + 37 / 4 + 4);
        RangeDecoder decoder(nullptr, 0);
        CHECK(decodesTo(bytes, symbols, &decoder));
        CHECK(decoder.consumedExactly());
        // A trailing zero is kept only where the decoder would otherwise read past its limit.
        if (!bytes.empty() && bytes.back() == 0) CHECK(decoder.position() == bytes.size() + 4);
    }
}

TEST_CASE("rangeDecoderRejectsBytesPastItsLastRead") {
    const std::vector<Symbol> symbols = mixedSymbols(3, 3000);
    std::vector<std::uint8_t> bytes = encode(symbols);
    RangeDecoder first(nullptr, 0);
    REQUIRE(decodesTo(bytes, symbols, &first));
    // Make the zeros it read past the end explicit: still the same stream, still exact.
    bytes.resize(std::size_t(first.position()), 0);
    RangeDecoder padded(nullptr, 0);
    CHECK(decodesTo(bytes, symbols, &padded));
    CHECK(padded.consumedExactly());
    bytes.push_back(0x55);
    RangeDecoder extra(nullptr, 0);
    CHECK(decodesTo(bytes, symbols, &extra)); // the extra byte is never reached...
    CHECK_FALSE(extra.consumedExactly());     // ...which is what makes it invalid
}

TEST_CASE("rangeDecoderRejectsAStringCutShort") {
    const std::vector<Symbol> symbols = mixedSymbols(5, 4000);
    std::vector<std::uint8_t> bytes = encode(symbols);
    REQUIRE(bytes.size() > 100);
    bytes.erase(bytes.end() - 40, bytes.end());
    RangeDecoder decoder(nullptr, 0);
    decodesTo(bytes, symbols, &decoder);
    CHECK(decoder.overrun());
    CHECK_FALSE(decoder.consumedExactly());
}

TEST_CASE("rangeDecoderRejectsAFirstWordOfAllOnes") {
    const std::uint8_t ones[] = {0xFF, 0xFF, 0xFF, 0xFF, 0x12};
    RangeDecoder decoder(ones, sizeof ones);
    CHECK_FALSE(decoder.valid());
    CHECK_FALSE(decoder.consumedExactly());
    const std::uint8_t almost[] = {0xFF, 0xFF, 0xFF, 0xFE};
    CHECK(RangeDecoder(almost, sizeof almost).valid());
}

TEST_CASE("rangeDecoderDecodesHostileBytesWithBoundedWork") {
    // Any byte string is some bit sequence, a function of the bytes alone, and each symbol
    // reads at most two bytes: after a step the range is at least 256 · 63 > 2^13, which two
    // shifts lift past 2^24 (run under ASan and UBSan by the sanitizer job).
    std::mt19937 rng(11);
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<std::uint8_t> bytes(std::size_t(rng() % 64));
        for (auto& b : bytes) b = std::uint8_t(rng());
        RangeDecoder first(bytes.data(), bytes.size()), second(bytes.data(), bytes.size());
        AdaptiveBit models[2][3];
        bool same = true;
        for (int i = 0; i < 2000; ++i) {
            const int a = i % 4 == 3 ? first.bypass() : first.bit(models[0][i % 3]);
            const int b = i % 4 == 3 ? second.bypass() : second.bit(models[1][i % 3]);
            same = same && a == b;
        }
        CHECK(same);
        CHECK(first.position() <= 4 + 2 * 2000);
    }
}

TEST_CASE("adaptiveBitKeepsBothIntervalsNonEmpty") {
    for (int bit : {0, 1}) {
        AdaptiveBit model;
        for (int i = 0; i < 100000; ++i) model.update(bit);
        CHECK(model.zeroProbability >= 63);
        CHECK(model.zeroProbability <= 65473);
    }
    // The first step is the Krichevsky-Trofimov estimate after one bit: 3/4.
    AdaptiveBit model;
    model.update(0);
    CHECK(model.zeroProbability == 49152);
    CHECK(AdaptiveBit::shiftFor(0) == 1);
    CHECK(AdaptiveBit::shiftFor(1) == 2);
    CHECK(AdaptiveBit::shiftFor(30) == 5);
    CHECK(AdaptiveBit::shiftFor(31) == 6);
    CHECK(AdaptiveBit::shiftFor(255) == 6);
}

TEST_CASE("rangeCoderMatchesTheSpecsTestVector") {
    // spec/FORMAT.md §17.1, vector 1: 40 adaptive bits of one context, bit i = 1 iff
    // i mod 3 = 0, then the bypass byte A5 most significant bit first.
    const std::vector<std::uint8_t> expected = {0x89, 0x48, 0x36, 0x5E, 0xAD, 0xD4};
    RangeEncoder encoder;
    AdaptiveBit model;
    for (int i = 0; i < 40; ++i) encoder.bit(model, i % 3 == 0);
    encoder.bypassBits(0xA5, 8);
    CHECK(encoder.finish() == expected);
    RangeDecoder decoder(expected.data(), expected.size());
    AdaptiveBit decoded;
    for (int i = 0; i < 40; ++i) CHECK(decoder.bit(decoded) == int(i % 3 == 0));
    CHECK(decoder.bypassBits(8) == 0xA5u);
    CHECK(decoder.consumedExactly());
}
