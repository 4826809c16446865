// mrmesh: the command-line tool. Exit codes: 0 success; 1 the mesh was read but cannot be
// processed; 2 usage, I/O or parse error.
#include "cli/Command.h"
#include "mesh/Error.h"

#include <mrmesh/version.h>

#include <cstdio>
#include <exception>
#include <new>

int main(int argc, char** argv) {
    using namespace mrmesh;
    CLI::App app{"mrmesh: compressed multiresolution triangle meshes (Eck et al., SIGGRAPH 95)", "mrmesh"};
    app.set_version_flag("--version", std::string("mrmesh ") + MRMESH_VERSION_STRING);
    app.require_subcommand(1);
    app.fallthrough();

    cli::Context ctx;
    app.add_flag("-q,--quiet", ctx.quiet, "Print nothing but errors");
    cli::addCheckCommand(app, ctx);
    cli::addConvertCommand(app, ctx);
    cli::addCompareCommand(app, ctx);
    cli::addRemeshCommand(app, ctx);
    cli::addEncodeCommand(app, ctx);
    cli::addDecodeCommand(app, ctx);
    cli::addInfoCommand(app, ctx);
    cli::addExportCommand(app, ctx);
    cli::addRenderCommand(app, ctx);
    cli::addSheetCommand(app, ctx);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return code == 0 ? 0 : 2;
    } catch (const Error& e) {
        std::fprintf(stderr, "mrmesh: %s\n", e.what());
        return e.exitCode();
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "mrmesh: out of memory\n");
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "mrmesh: internal error: %s\n", e.what());
        return 1;
    }
    return ctx.exitCode;
}
