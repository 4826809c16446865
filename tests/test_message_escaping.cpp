// Messages quote the input (a bad token, a header line, a JSON parser's excerpt): they must
// not pass its control characters to the terminal nor its invalid UTF-8 to JSON reports.
#include "convert/MeshIO.h"
#include "mesh/Error.h"
#include "mesh/MessageText.h"
#include "support/ReaderTestUtil.h"

#include <doctest/doctest.h>

#include <cstdint>
#include <functional>
#include <string>

using namespace mrmesh;
using namespace mrmesh::test;

namespace {

// Checked without escapeForMessage, which is what is under test: no C0 control or DEL byte,
// and every byte of 0x80 or more in a well-formed UTF-8 sequence.
bool printableUtf8(const std::string& s) {
    for (std::size_t i = 0; i < s.size();) {
        const auto b = std::uint8_t(s[i]);
        if (b < 0x20 || b == 0x7f) return false;
        std::size_t n = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 0;
        if (n == 0 || i + n > s.size()) return false;
        for (std::size_t k = 1; k < n; ++k)
            if ((std::uint8_t(s[i + k]) & 0xc0) != 0x80) return false;
        if (n == 2 && b < 0xc2) return false; // overlong
        i += n;
    }
    return true;
}

std::string errorMessage(const std::function<void()>& call) {
    try {
        call();
    } catch (const Error& e) {
        return e.what();
    }
    FAIL("expected mrmesh::Error");
    return {};
}

} // namespace

TEST_CASE("escapeForMessageEscapesControlsAndInvalidUtf8AndKeepsValidUtf8") {
    CHECK(escapeForMessage("plain text, \\ and 'quotes'") == "plain text, \\ and 'quotes'");
    CHECK(escapeForMessage("a\tb\nc\rd") == "a\\tb\\nc\\rd");
    CHECK(escapeForMessage("\x1b[31mred\x7f") == "\\x1b[31mred\\x7f");
    CHECK(escapeForMessage(std::string("nul\0here", 8)) == "nul\\x00here");
    // Two-, three- and four-byte characters are kept.
    CHECK(escapeForMessage("caf\xc3\xa9 \xe2\x89\xa4 \xf0\x9f\x90\x84") ==
          "caf\xc3\xa9 \xe2\x89\xa4 \xf0\x9f\x90\x84");
    // C1 controls (CSI is U+009B), stray, overlong, surrogate, cut short and beyond U+10FFFF.
    CHECK(escapeForMessage("\xc2\x9b") == "\\xc2\\x9b");
    CHECK(escapeForMessage("\xff\x80") == "\\xff\\x80");
    CHECK(escapeForMessage("\xc0\xaf") == "\\xc0\\xaf");
    CHECK(escapeForMessage("\xed\xa0\x80") == "\\xed\\xa0\\x80");
    CHECK(escapeForMessage("\xe2\x89") == "\\xe2\\x89");
    CHECK(escapeForMessage("\xf4\x90\x80\x80") == "\\xf4\\x90\\x80\\x80");
    CHECK(escapeForMessage("\xc3(") == "\\xc3(");
    // Idempotent, so that mrmesh::Error escaping a message built from escaped parts is harmless.
    const std::string once = escapeForMessage("\x1b\xff\xc3\xa9\t");
    CHECK(escapeForMessage(once) == once);
}

TEST_CASE("excerptForMessageCutsLongInputAfterEightyCharacters") {
    CHECK(excerptForMessage(std::string(80, 'a')) == std::string(80, 'a'));
    CHECK(excerptForMessage(std::string(81, 'a')) == std::string(80, 'a') + "...");
    // Characters, not bytes: an escape or a multibyte character counts once.
    std::string accents;
    for (int i = 0; i < 100; ++i) accents += "\xc3\xa9";
    std::string cut = excerptForMessage(accents, 3);
    CHECK(cut == "\xc3\xa9\xc3\xa9\xc3\xa9...");
    CHECK(excerptForMessage("\x01\x02\x03\x04", 2) == "\\x01\\x02...");
}

TEST_CASE("errorMessagesEscapeWhatTheyQuote") {
    // Error itself escapes, whatever built the message.
    Error e(ErrorKind::Parse, "f\x1b.obj: line 1: \xff");
    CHECK(std::string(e.what()) == "f\\x1b.obj: line 1: \\xff");
    CHECK(e.kind() == ErrorKind::Parse);
}

TEST_CASE("objTokenWithControlCharactersAndInvalidUtf8IsEscapedInTheError") {
    auto bytes = bytesOf("v 0 0 0\nv 1 0 0\nv 0 \x1b[2J\x07\xff\xfe\xc3\xa9 0\nf 1 2 3\n");
    std::string msg = parseErrorMessage([&] { readObj(bytes, "t.obj"); }, "t.obj");
    CHECK_MESSAGE(printableUtf8(msg), msg);
    CHECK(msg == "t.obj: line 3: bad coordinate: '\\x1b[2J\\x07\\xff\\xfe\xc3\xa9'");
}

TEST_CASE("longInputTokensAreCutInTheError") {
    auto bytes = bytesOf("v 0 0 " + std::string(5000, '9') + "x\n");
    std::string msg = parseErrorMessage([&] { readObj(bytes, "t.obj"); }, "t.obj");
    CHECK(msg.find(std::string(80, '9') + "...'") != std::string::npos);
    CHECK(msg.size() < 150);
}

TEST_CASE("plyHeaderTextIsEscapedInErrorsAndWarnings") {
    auto badFormat = bytesOf("ply\nformat bin\x1b]0;owned\x07\xc3(ary 1.0\nend_header\n");
    std::string msg = parseErrorMessage([&] { readPly(badFormat, "t.ply"); }, "t.ply");
    CHECK_MESSAGE(printableUtf8(msg), msg);
    CHECK(msg.find("'bin\\x1b]0;owned\\x07\\xc3(ary'") != std::string::npos);

    auto badElement = bytesOf("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                              "property float z\nelement \x9b\x1b" +
                              std::string(200, 'e') + " 99999\nproperty float x\nend_header\n");
    msg = parseErrorMessage([&] { readPly(badElement, "t.ply"); }, "t.ply");
    CHECK_MESSAGE(printableUtf8(msg), msg);
    CHECK(msg.find("element '\\x9b\\x1beeee") != std::string::npos);
    CHECK(msg.find("eee...'") != std::string::npos);

    // A skipped line is quoted in the warning, as escaped as an error.
    auto junk =
        bytesOf("ply\nformat ascii 1.0\nby \x1b[1mBlender\xe9\t2.47\nelement vertex 3\nproperty float x\n"
                "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    ImportedMesh m = readPly(junk, "t.ply");
    REQUIRE(m.warnings.size() == 1);
    CHECK_MESSAGE(printableUtf8(m.warnings[0]), m.warnings[0]);
    CHECK(m.warnings[0].find("'by \\x1b[1mBlender\\xe9\\t2.47'") != std::string::npos);
}

TEST_CASE("plyElementNamesInNotesAreEscaped") {
    auto bytes = bytesOf("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                         "property float z\nproperty uchar \xff\x1b\nelement face 1\n"
                         "property list uchar int vertex_indices\nelement m\xc3\xa9ta\xfe 0\nproperty int a\n"
                         "end_header\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n");
    ImportedMesh m = readPly(bytes, "t.ply");
    CHECK(hasNoteContaining(m, "vertex.\\xff\\x1b"));
    CHECK(hasNoteContaining(m, "element m\xc3\xa9ta\\xfe"));
    for (const std::string& n : m.notes) CHECK_MESSAGE(printableUtf8(n), n);
}

TEST_CASE("gltfJsonSyntaxErrorIsEscapedInTheError") {
    // The JSON parser's message quotes what it last read; it writes a control character as
    // <U+001B> itself, but passes bytes that are not UTF-8 on as they are.
    auto bytes = bytesOf("{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [\x1b[31m\xff\xfe]}");
    std::string msg = errorMessage([&] { readGltf(bytes, "t.gltf", ""); });
    CHECK_MESSAGE(printableUtf8(msg), msg);
    CHECK_MESSAGE(msg.find("t.gltf: invalid glTF: ") == 0, msg);
    CHECK_MESSAGE(msg.find("last read: '\"meshes\": [<U+001B>'") != std::string::npos, msg);

    auto invalidUtf8 = bytesOf("{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [\xff\xfe\xfd]}");
    msg = errorMessage([&] { readGltf(invalidUtf8, "t.gltf", ""); });
    CHECK_MESSAGE(printableUtf8(msg), msg);
    CHECK_MESSAGE(msg.find("last read: '\"meshes\": [\\xff'") != std::string::npos, msg);

    // An excerpt of a long string the parser stopped in is cut.
    auto longString =
        bytesOf("{\"asset\": {\"version\": \"2.0\"}, \"x\": \"" + std::string(3000, 'q') + "\x01\"}");
    msg = errorMessage([&] { readGltf(longString, "t.gltf", ""); });
    CHECK_MESSAGE(printableUtf8(msg), msg);
    CHECK_MESSAGE(msg.find("last read: '\"" + std::string(79, 'q') + "...'") != std::string::npos, msg);
    CHECK_MESSAGE(msg.size() < 400, msg);
}
