// The huygens CLI as a user runs it: the default scene to EXR, and bad input giving one
// clear line and a non-zero exit.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <tuple>
#include <vector>

#include "huygens/image.hpp"

namespace fs = std::filesystem;

namespace {

struct Result {
    int status = -1;
    std::string output;  // stdout and stderr
};

Result runCommand(const std::string& command) {
    Result result;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return result;
    std::array<char, 4096> buffer;
    while (std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) result.output.append(buffer.data(), n);
    const int status = pclose(pipe);
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    return result;
}

Result run(const std::string& arguments) { return runCommand(std::string(HUYGENS_CLI) + " " + arguments + " 2>&1"); }

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("huygens-cli-test-" + std::to_string(getpid()));
    fs::create_directories(dir);
    return dir / name;
}

// The temporary files (NAME.tmp-<pid>-<n>) in `directory`.
std::vector<std::string> temporariesIn(const fs::path& directory) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(directory))
        if (entry.path().filename().string().find(".tmp-") != std::string::npos)
            names.push_back(entry.path().filename().string());
    return names;
}

// The error is one line, starts with "huygens: error:", and names what is wrong.
void expectOneLineError(const Result& r, const std::string& mentions) {
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.status, 2) << "internal error instead of a clear one: " << r.output;
    std::istringstream lines(r.output);
    std::string line, errorLine;
    int errorLines = 0;
    while (std::getline(lines, line))
        if (line.rfind("huygens: error:", 0) == 0) ++errorLines, errorLine = line;
    EXPECT_EQ(errorLines, 1) << r.output;
    EXPECT_NE(errorLine.find(mentions), std::string::npos) << "'" << errorLine << "' should mention " << mentions;
}

TEST(Cli, DefaultSceneRendersToAValidExr) {
    const fs::path out = scratch("default.exr");
    const Result r = run("render --width 64 --height 64 --validation -o " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    huygens::ImageMetadata meta;
    const huygens::Image image = huygens::readExr(out, &meta);
    EXPECT_EQ(image.width, 64);
    EXPECT_EQ(image.height, 64);
    double sum = 0.0;
    for (float v : image.layers.at(0).pixels) {
        ASSERT_TRUE(std::isfinite(v));
        sum += v;
    }
    EXPECT_GT(sum, 0.0) << "black image";
    EXPECT_EQ(meta.samplesPerPixel, 1);
    EXPECT_NE(meta.software.find("huygens"), std::string::npos);
    EXPECT_EQ(meta.scene, "wave-optics");
    for (const auto& entry : fs::directory_iterator(out.parent_path()))
        EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << "left a temporary file";
}

TEST(Cli, AovsHalfFloatAndPreview) {
    const fs::path out = scratch("aovs.exr"), png = scratch("aovs.png");
    const Result r =
        run("render --width 32 --height 24 --spp 2 --seed 7 --half --aov albedo,normal --aov depth "
            "--aov position --validation --quiet -o " +
            out.string() + " --preview " + png.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(r.output.empty()) << "--quiet prints nothing: " << r.output;
    const huygens::Image image = huygens::readExr(out);
    EXPECT_NE(image.find("albedo.R"), nullptr);
    EXPECT_NE(image.find("normal.X"), nullptr);
    EXPECT_NE(image.find("depth.Z"), nullptr);
    EXPECT_NE(image.find("position.X"), nullptr);
    EXPECT_TRUE(fs::exists(png));
}

TEST(Cli, VersionHelpAndDevices) {
    EXPECT_NE(run("--version").output.find("huygens 0."), std::string::npos);
    const Result help = run("render --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.output.find("--spp"), std::string::npos);
    const Result devices = run("devices");
    EXPECT_EQ(devices.status, 0) << devices.output;
    EXPECT_NE(devices.output.find("0: "), std::string::npos);
}

// `huygens bench --startup` names every pipeline of a plt render and sums the steps.
TEST(Cli, StartupBenchmarkNamesEachPipeline) {
    const Result r = run("bench --startup builtin:cornell-box --width 8 --height 8 --validation");
    EXPECT_EQ(r.status, 0) << r.output;
    for (const char* line : {"engine (instance, device)", "scene load", "pipeline solve", "pipeline sample",
                             "pipeline gbuffer", "pipeline accumulate", "first frame", "total"})
        EXPECT_NE(r.output.find(line), std::string::npos) << line << " missing in:\n" << r.output;
}

// `--startup-mode spatiotemporal`: the resampling passes' pipelines are made, side by side
// with the solve, and named; an unknown mode is refused.
TEST(Cli, StartupBenchmarkOfAResamplingMode) {
    const Result r =
        run("bench --startup builtin:cornell-box --startup-mode spatiotemporal --width 8 --height 8 --validation");
    EXPECT_EQ(r.status, 0) << r.output;
    for (const char* line : {"spatiotemporal 1 spp", "pipeline solve", "pipeline temporal", "pipeline spatial", "total"})
        EXPECT_NE(r.output.find(line), std::string::npos) << line << " missing in:\n" << r.output;
    // The spatial pass resolves what it chooses: a scene without mirrors has no final pass
    // in spatiotemporal mode, and temporal mode has one.
    EXPECT_EQ(r.output.find("pipeline final"), std::string::npos) << r.output;
    const Result temporal = run("bench --startup builtin:cornell-box --startup-mode temporal --width 8 --height 8");
    EXPECT_EQ(temporal.status, 0) << temporal.output;
    EXPECT_NE(temporal.output.find("pipeline final"), std::string::npos) << temporal.output;
    const Result bad = run("bench --startup --startup-mode sideways");
    EXPECT_NE(bad.status, 0);
    EXPECT_NE(bad.output.find("--startup-mode"), std::string::npos) << bad.output;
}

// `huygens bench SCENE` prints the paper's Table 1: a row per run and pass group, the
// buffers, and the ratios, for pairwise MIS and for 1/Z.
TEST(Cli, FrameBenchmarkPrintsTheRatios) {
    const Result r = run("bench builtin:cornell-box --width 16 --height 16 --repeats 1 --validation");
    EXPECT_EQ(r.status, 0) << r.output;
    for (const char* line : {"plt 1 spp", "plt 2 spp", "spatiotemporal 1 spp", "... with 1/Z", "spatial",
                             "reservoirs A beams", "spatiotemporal 1 spp / plt 1 spp",
                             "spatiotemporal 1 spp / plt 2 spp", "the same with 1/Z", "... full storage",
                             "the same with full storage", "per stored beam"})
        EXPECT_NE(r.output.find(line), std::string::npos) << line << " missing in:\n" << r.output;
}

TEST(Cli, BadInputGivesOneLineAndNonZeroExit) {
    const std::string out = " -o " + scratch("bad.exr").string();
    expectOneLineError(run("render /no/such/scene.gltf" + out), "/no/such/scene.gltf");
    expectOneLineError(run("render --width 0" + out), "0x512");
    expectOneLineError(run("render --spp 0" + out), "--spp");
    expectOneLineError(run("render --camera nope" + out), "nope");
    expectOneLineError(run("render --aov shininess" + out), "shininess");
    expectOneLineError(run("render -o /no/such/dir/x.exr"), "/no/such/dir");
    expectOneLineError(run("render -o " + scratch("x.png").string()), ".exr");
    expectOneLineError(run("render builtin:nope" + out), "nope");
    expectOneLineError(run("render --device 42" + out), "--device 42");

    const fs::path broken = scratch("broken.gltf");
    std::ofstream(broken) << "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ ";
    expectOneLineError(run("render " + broken.string() + out), "broken.gltf");
    EXPECT_FALSE(fs::exists(scratch("bad.exr"))) << "no output after a failure";
}

// One file per class of hostile input (tests/scene/hostile_input_test.cpp has the
// loader's side): the CLI exits 1 with one line naming the problem, and leaves no output
// and no temporary file.
TEST(Cli, HostileScenesAreOneLineAndLeaveNoOutput) {
    const fs::path folder = scratch("hostile");
    fs::create_directories(folder);
    const fs::path out = folder / "out.exr";
    const std::string triangle =
        R"("buffers": [{"byteLength": 36, "uri": "URI"}], "bufferViews": [{"buffer": 0, "byteLength": 36}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0}MATERIAL}]}], "nodes": [{"mesh": 0}],
           "scenes": [{"nodes": [0]}])";
    auto scene = [&](const std::string& name, const std::string& uri, const std::string& extra = "",
                     const std::string& material = "") {
        std::string body = triangle;
        body.replace(body.find("URI"), 3, uri);
        body.replace(body.find("MATERIAL"), 8, material.empty() ? "" : ", \"material\": 0");
        std::ofstream(folder / name) << R"({"asset": {"version": "2.0"}, )" << body << extra
                                     << (material.empty() ? "" : ", \"materials\": [" + material + "]") << "}";
        return (folder / name).string();
    };
    std::ofstream(folder / "deep.gltf") << R"({"asset": {"version": "2.0"}, "extras": )" << std::string(15000, '[')
                                        << std::string(15000, ']') << "}";
    const struct {
        std::string file;
        const char* mentions;
    } cases[] = {
        {(folder / "deep.gltf").string(), "JSON nests 15001 levels deep"},
        {scene("dir.gltf", "."), "names a directory"},
        {scene("up.gltf", "../../../../../../../../etc/passwd"), "points outside the scene's folder"},
        {scene("dev.gltf", "../../../../../../../../dev/zero"), "points outside the scene's folder"},
        {scene("ior.gltf", "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA", "",
               R"({"extensions": {"KHR_materials_ior": {"ior": 1e30}}})"),
         "ior must be a refractive index in [1, 10]"},
        {"/dev/zero", "not a regular file"},
    };
    for (const auto& c : cases) {
        expectOneLineError(run("render " + c.file + " -o " + out.string()), c.mentions);
        EXPECT_FALSE(fs::exists(out)) << c.file;
        EXPECT_TRUE(temporariesIn(folder).empty()) << c.file;
    }
    // A zero-length GLB buffer.
    std::string json = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":0}]})";
    while (json.size() % 4) json += ' ';
    std::string glb = "glTF";
    auto u32 = [&](std::uint32_t v) { glb.append(reinterpret_cast<const char*>(&v), 4); };
    u32(2), u32(std::uint32_t(20 + json.size())), u32(std::uint32_t(json.size())), glb += "JSON", glb += json;
    std::ofstream(folder / "zero.glb", std::ios::binary) << glb;
    expectOneLineError(run("render " + (folder / "zero.glb").string() + " -o " + out.string()),
                       "byteLength must be at least 1");
    EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, BadEnvironmentsAreOneLine) {
    const std::string out = " -o " + scratch("env.exr").string();
    expectOneLineError(run("render --env /no/such/sky.hdr" + out), "/no/such/sky.hdr");
    expectOneLineError(run("render --env constant:1,2" + out), "constant:R,G,B");
    expectOneLineError(run("render --env constant:-1,0,0" + out), "[0, 1e6]");
    expectOneLineError(run("render --env-intensity 2" + out), "--env-intensity");
    expectOneLineError(run("render --env constant:1 --env-intensity -3" + out), "--env-intensity");
    expectOneLineError(run("render --env constant:1 --env-rotation nan" + out), "--env-rotation");
    const std::filesystem::path notAMap = scratch("sky.png");
    std::ofstream(notAMap) << "x";
    expectOneLineError(run("render --env " + notAMap.string() + out), ".exr or .hdr");
    EXPECT_FALSE(std::filesystem::exists(scratch("env.exr")));
}

TEST(Cli, AbsurdResamplingOptionsAreOneLine) {
    const std::string out = " -o " + scratch("bad-resampling.exr").string();
    expectOneLineError(run("render --frames 0" + out), "--frames");
    expectOneLineError(run("render --mode restir" + out), "spatiotemporal");
    expectOneLineError(run("render --beams-per-pixel 9" + out), "--beams-per-pixel");
    expectOneLineError(run("render --neighbours 40" + out), "--neighbours");
    expectOneLineError(run("render --direct-neighbours -1" + out), "--direct-neighbours");
    expectOneLineError(run("render --bias maybe" + out), "maybe");
    expectOneLineError(run("render --target light" + out), "light");
    expectOneLineError(run("render --history forever" + out), "forever");
    expectOneLineError(run("render --beam-storage tiny" + out), "tiny");
    expectOneLineError(run("render --glossy-x2 shiny" + out), "shiny");
    expectOneLineError(run("render --mirror-receivers sometimes" + out), "--mirror-receivers");
    expectOneLineError(run("render --radius 30" + out), "--radius");
    expectOneLineError(run("render --jitter sometimes" + out), "sometimes");
    expectOneLineError(run("render --orbit 1000" + out), "--orbit");
    expectOneLineError(run("render --frames 2 -o " + scratch("f_%d_%d.exr").string()), "%d");
    EXPECT_FALSE(fs::exists(scratch("bad-resampling.exr")));
}

// Beyond the device's storage-buffer range the per-pixel buffers cannot be bound: a clear
// error naming the size (lavapipe binds 128 MiB: about 2.1 megapixels at 64 B each).
TEST(Cli, ImageTooLargeForTheDeviceIsOneLine) {
    const std::string out = " -o " + scratch("too-large.exr").string();
    expectOneLineError(run("render --width 8192 --height 8192" + out), "8192x8192");
    EXPECT_FALSE(fs::exists(scratch("too-large.exr")));
}

TEST(Cli, FramePatternWritesEveryFrame) {
    const std::string pattern = scratch("frame_%02d.exr").string();
    const Result r = run("render builtin:cornell-box --width 32 --height 32 --frames 3 --validation -q -o " + pattern);
    ASSERT_EQ(r.status, 0) << r.output;
    for (int f = 0; f < 3; ++f) {
        huygens::ImageMetadata meta;
        const huygens::Image image = huygens::readExr(scratch("frame_0" + std::to_string(f) + ".exr"), &meta);
        EXPECT_EQ(image.width, 32);
        EXPECT_EQ(meta.extra.at("mode"), "spatiotemporal") << "the default for --frames > 1";
        EXPECT_EQ(meta.extra.at("frame"), std::to_string(f + 1));
    }
}

// A reference rendered in pieces (--pause-after, then --resume) is the one-piece image:
// each piece draws its own rounds of the seed's sequence, so only the order of the sums
// differs. Reusing the first piece's random numbers would differ by the full noise. The
// AOVs are asked for out of the EXR's (sorted) layer order: the checkpoint's layers must
// be matched by name, not by position.
TEST(Cli, ReferenceResumedInPiecesEqualsTheOnePieceImage) {
    const std::string scene = "reference builtin:brewster --width 16 --height 16 --aov depth,albedo --validation ";
    const fs::path one = scratch("ref-one.exr"), pieces = scratch("ref-pieces.exr");
    const fs::path checkpoint = scratch("ref-pieces.partial.exr");
    ASSERT_EQ(run(scene + "--spp 6 -q -o " + one.string()).status, 0);

    const Result paused = run(scene + "--spp 6 --checkpoint-every 2 --pause-after 3 -o " + pieces.string());
    ASSERT_EQ(paused.status, 0) << paused.output;
    EXPECT_NE(paused.output.find("paused at 3/6 spp"), std::string::npos) << paused.output;
    EXPECT_FALSE(fs::exists(pieces)) << "no output before the last sample";
    huygens::ImageMetadata partialMeta;
    huygens::readExr(checkpoint, &partialMeta);
    EXPECT_EQ(partialMeta.samplesPerPixel, 3);

    const Result resumed = run(scene + "--spp 6 --checkpoint-every 2 --resume -o " + pieces.string());
    ASSERT_EQ(resumed.status, 0) << resumed.output;
    EXPECT_FALSE(fs::exists(checkpoint)) << "the checkpoint goes once the reference is written";
    huygens::ImageMetadata meta;
    const huygens::Image a = huygens::readExr(pieces, &meta), b = huygens::readExr(one);
    EXPECT_EQ(meta.samplesPerPixel, 6);
    EXPECT_EQ(meta.extra.at("reference.seed"), "0");
    for (const char* first : {"R", "depth.Z", "albedo.R"}) {
        const huygens::ImageLayer *pa = a.find(first), *pb = b.find(first);
        ASSERT_TRUE(pa && pb) << first;
        ASSERT_EQ(pa->pixels.size(), pb->pixels.size()) << first;
        double difference = 0.0, total = 0.0;
        for (std::size_t i = 0; i < pa->pixels.size(); ++i) {
            difference += std::abs(pa->pixels[i] - pb->pixels[i]);
            total += std::abs(pb->pixels[i]);
        }
        ASSERT_GT(total, 0.0) << first;
        EXPECT_LT(difference / total, 1e-6) << first << ": the pieces differ from the one-piece render";
    }

    // A finished reference extends to more samples the same way.
    const Result extended = run(scene + "--spp 8 --resume -q -o " + pieces.string());
    ASSERT_EQ(extended.status, 0) << extended.output;
    huygens::readExr(pieces, &meta);
    EXPECT_EQ(meta.samplesPerPixel, 8);
}

TEST(Cli, ReferenceResumeRefusesWhatItCannotContinue) {
    const std::string scene = "reference builtin:brewster --width 16 ";
    const fs::path out = scratch("ref-refuse.exr");
    expectOneLineError(run(scene + "--spp 4 --resume -o " + out.string()), "nothing to resume");
    ASSERT_EQ(run(scene + "--height 16 --spp 4 --checkpoint-every 1 --pause-after 1 -q -o " + out.string()).status, 0);
    expectOneLineError(run(scene + "--height 16 --spp 4 -o " + out.string()), "--resume");
    expectOneLineError(run(scene + "--height 16 --spp 4 --seed 5 --resume -o " + out.string()), "seed 0");
    expectOneLineError(run(scene + "--height 12 --spp 4 --resume -o " + out.string()), "height 16");
    expectOneLineError(run(scene + "--spp 4 --checkpoint-every 0 -o " + out.string()), "--checkpoint-every");
    expectOneLineError(run(scene + "--spp 4 --pause-after 0 -o " + out.string()), "--pause-after 0 must be at least 1");
    expectOneLineError(run(scene + "--spp 4 -o " + scratch("x.partial.exr").string()), ".partial.exr");
    EXPECT_FALSE(fs::exists(out));
}

// The CLI started in the background (no shell between) with its output in `log`.
pid_t spawn(const std::string& arguments, const fs::path& log) {
    std::vector<std::string> words;
    std::istringstream split(arguments);
    for (std::string word; split >> word;) words.push_back(word);
    const pid_t pid = fork();
    if (pid == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
        std::vector<char*> argv = {const_cast<char*>(HUYGENS_CLI)};
        for (std::string& word : words) argv.push_back(word.data());
        argv.push_back(nullptr);
        execv(HUYGENS_CLI, argv.data());
        _exit(127);
    }
    return pid;
}

// The exit status of `pid` after `signal` arrives `delay` into its run. -1: the signal
// killed it, which only happens before main() installs the handlers (while the kernel
// and the dynamic loader start the process: nothing is written then either).
int signalAfter(pid_t pid, int signal, std::chrono::milliseconds delay) {
    std::this_thread::sleep_for(delay);
    kill(pid, signal);
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string fileText(const fs::path& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// SIGINT and SIGTERM at any moment (loading, compiling, rendering): exit 130 / 143 with
// one line, and no output file or temporary left (docs/cli.md "Signals").
TEST(Cli, SignalsStopARenderAndLeaveNoFile) {
    const fs::path out = scratch("signalled.exr"), log = scratch("signalled.log");
    const std::string endless = "render builtin:cornell-box --width 16 --height 16 --spp 1000000 -o " + out.string();
    for (const auto& [signal, delay, status] :
         {std::tuple{SIGTERM, 1000, 143}, std::tuple{SIGINT, 3000, 130}, std::tuple{SIGTERM, 8000, 143}}) {
        const int exit = signalAfter(spawn(endless, log), signal, std::chrono::milliseconds(delay));
        const std::string output = fileText(log);
        EXPECT_EQ(exit, status) << "signal " << signal << " after " << delay << " ms: " << output;
        EXPECT_NE(output.find("huygens: interrupted (SIG"), std::string::npos) << output;
        EXPECT_FALSE(fs::exists(out)) << "after " << delay << " ms";
        EXPECT_TRUE(temporariesIn(out.parent_path()).empty()) << "after " << delay << " ms";
    }
}

// SIGTERM spread over a render whose writing is a large part of its run (16 MB of EXR):
// every run ends with the output whole or absent, never a temporary file.
TEST(Cli, SignalsDuringTheWriteLeaveTheOutputWholeOrAbsent) {
    const fs::path out = scratch("written.exr"), log = scratch("written.log");
    const std::string render =
        "render --mode preview --width 1024 --height 1024 --aov albedo,normal,depth,position,motion -q -o " +
        out.string();
    const auto start = std::chrono::steady_clock::now();
    ASSERT_EQ(run(render).status, 0);
    const auto whole = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start);
    constexpr int kTries = 8;
    for (int i = 0; i < kTries; ++i) {
        fs::remove(out);
        const auto delay = whole * (2 * i + 1) / (2 * kTries);
        const int exit = signalAfter(spawn(render, log), SIGTERM, delay);
        EXPECT_TRUE(exit == 0 || exit == 143 || (exit == -1 && i == 0))
            << "exit " << exit << " after " << delay.count() << " ms";
        EXPECT_TRUE(temporariesIn(out.parent_path()).empty()) << "after " << delay.count() << " ms";
        if (fs::exists(out)) EXPECT_NO_THROW(huygens::readExr(out)) << "after " << delay.count() << " ms";
    }
}

// The same scene, options and seed give bit-identical pixels: run to run, and across
// lavapipe's thread counts (LP_NUM_THREADS), in plt and in spatiotemporal resampling.
TEST(Cli, RendersAreBitIdenticalAcrossRunsAndThreadCounts) {
    for (const std::string mode : {"plt --spp 2", "spatiotemporal --frames 3"}) {
        const std::string render =
            "render builtin:cornell-box --width 24 --height 24 --seed 3 -q --aov depth --mode " + mode + " -o ";
        std::vector<huygens::Image> images;
        int index = 0;
        for (const char* threads : {"1", "2", "2"}) {
            const fs::path out = scratch("determinism-" + std::to_string(index++) + ".exr");
            const Result r = runCommand(std::string("LP_NUM_THREADS=") + threads + " " + HUYGENS_CLI + " " + render +
                                        out.string() + " 2>&1");
            ASSERT_EQ(r.status, 0) << r.output;
            images.push_back(huygens::readExr(out));
        }
        for (std::size_t i = 1; i < images.size(); ++i) {
            ASSERT_EQ(images[i].layers.size(), images[0].layers.size());
            for (std::size_t l = 0; l < images[0].layers.size(); ++l)
                EXPECT_TRUE(images[i].layers[l].pixels == images[0].layers[l].pixels)
                    << mode << ": run " << i << " differs in layer " << l
                    << (i == 1 ? " (LP_NUM_THREADS 2 vs 1)" : " (a second run)");
        }
    }
}

TEST(Cli, UnknownFlagOrMalformedValueIsOneLine) {
    expectOneLineError(run("render --no-such-flag"), "--no-such-flag");
    expectOneLineError(run("render --seed -1"), "--seed");
    expectOneLineError(run("render --width abc"), "--width");
}

// A 4x3 RGBA EXR with a gradient, written without a device.
fs::path writeTestExr(const std::string& name, int width, float offset) {
    huygens::Image image;
    image.width = width;
    image.height = 3;
    huygens::ImageLayer layer{{"R", "G", "B", "A"}, {}};
    for (int i = 0; i < width * 3; ++i) layer.pixels.insert(layer.pixels.end(), {0.1f * i + offset, 0.5f, 1.0f, 1.0f});
    image.layers.push_back(layer);
    const fs::path path = scratch(name);
    huygens::writeExr(path, image, {});
    return path;
}

TEST(Cli, CompareImageWithItself) {
    const std::string a = writeTestExr("cmp-a.exr", 4, 0.0f).string();
    const Result r = run("compare " + a + " " + a);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("PSNR  inf dB"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("SSIM  1.000000"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("RMAE  0\n"), std::string::npos) << r.output;
}

TEST(Cli, CompareJson) {
    const std::string a = writeTestExr("cmp-a.exr", 4, 0.0f).string();
    const std::string b = writeTestExr("cmp-b.exr", 4, 0.05f).string();
    const Result same = run("compare --json " + a + " " + a);
    ASSERT_EQ(same.status, 0) << same.output;
    EXPECT_EQ(same.output, "{\"psnr\": null, \"ssim\": 1, \"rmae\": 0, \"mean_ratio\": 1}\n");
    const Result r = run("compare " + a + " " + b + " --json");
    ASSERT_EQ(r.status, 0) << r.output;
    double psnr = 0, ssim = 0, rmae = 0, meanRatio = 0;
    ASSERT_EQ(std::sscanf(r.output.c_str(), "{\"psnr\": %lf, \"ssim\": %lf, \"rmae\": %lf, \"mean_ratio\": %lf}", &psnr,
                          &ssim, &rmae, &meanRatio),
              4)
        << r.output;
    EXPECT_LT(meanRatio, 1.0) << "the image is the reference darkened by 0.05";
    EXPECT_GT(psnr, 10.0);
    EXPECT_TRUE(std::isfinite(psnr));
    EXPECT_GT(ssim, 0.0);
    EXPECT_LT(ssim, 1.0);
    EXPECT_GT(rmae, 0.0);
}

TEST(Cli, CompareRegionScoresOnlyItsPixels) {
    // RMAE's sums run over the region's pixels only: the region scores differently.
    const std::string a = writeTestExr("cmp-a.exr", 4, 0.0f).string();
    const std::string b = writeTestExr("cmp-b.exr", 4, 0.05f).string();
    const Result whole = run("compare --json " + a + " " + b);
    const Result region = run("compare --json --region 1,0,2,3 " + a + " " + b);
    ASSERT_EQ(region.status, 0) << region.output;
    EXPECT_NE(whole.output, region.output);
    const Result same = run("compare --json --region 1,1,3,2 " + a + " " + a);
    EXPECT_EQ(same.output, "{\"psnr\": null, \"ssim\": 1, \"rmae\": 0, \"mean_ratio\": 1}\n");
    expectOneLineError(run("compare --region 2,0,3,3 " + a + " " + b), "not inside the image's 4x3 pixels");
    expectOneLineError(run("compare --region 0,0,0,3 " + a + " " + b), "--region");
    expectOneLineError(run("compare --region 1,2 " + a + " " + b), "--region");
}

TEST(Cli, CompareBadInputIsOneLine) {
    const std::string a = writeTestExr("cmp-a.exr", 4, 0.0f).string();
    const std::string wide = writeTestExr("cmp-wide.exr", 5, 0.0f).string();
    expectOneLineError(run("compare /no/such/image.exr " + a), "/no/such/image.exr");
    expectOneLineError(run("compare " + a + " /no/such/reference.exr"), "/no/such/reference.exr");
    expectOneLineError(run("compare " + a + " " + wide), "4x3 but reference is 5x3");
    expectOneLineError(run("compare " + a), "reference");
}

TEST(Cli, NoVulkanDriverIsAClearError) {
    // Point the loader at a driver manifest that does not exist: as on a machine without
    // mesa-vulkan-drivers.
    const std::string noDriver = "VK_ICD_FILENAMES=/nonexistent/icd.json VK_DRIVER_FILES=/nonexistent/icd.json ";
    const Result r = runCommand(noDriver + HUYGENS_CLI + " render -o " + scratch("nodriver.exr").string() + " 2>&1");
    expectOneLineError(r, "Vulkan");
    EXPECT_FALSE(fs::exists(scratch("nodriver.exr")));
}

}  // namespace
