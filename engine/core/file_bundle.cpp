// SPDX-License-Identifier: Apache-2.0
#include "core/file_bundle.h"

#include <algorithm>
#include <fstream>
#include <iterator>

#include "core/atomic_file.h"
#include "core/byte_stream.h"
#include "core/errors.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t kBundleMagic = 0x42464343;  // "CCFB" little-endian
// Far above any file of a run folder (a gallery PNG, a checkpoint); a length past it is damage.
constexpr std::uint64_t kMaxBundledFileBytes = std::uint64_t{1} << 31;
constexpr std::uint64_t kMaxBundledFiles = 1u << 20;

std::string readWhole(const fs::path& file) {
    std::ifstream stream(file, std::ios::binary);
    if (!stream) {
        throw InputError(file.string() + ": cannot be read to send");
    }
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

}  // namespace

bool isSafeBundlePath(const std::string& path) {
    if (path.empty() || path.front() == '/' || path.find('\\') != std::string::npos ||
        path.find('\0') != std::string::npos) {
        return false;
    }
    std::size_t start = 0;
    while (start <= path.size()) {
        const std::size_t end = std::min(path.find('/', start), path.size());
        const std::string part = path.substr(start, end - start);
        if (part.empty() || part == "." || part == "..") {
            return false;
        }
        start = end + 1;
    }
    return true;
}

FileBundle bundleFolder(const fs::path& root, const std::string& folder) {
    FileBundle bundle;
    const fs::path base = root / folder;
    if (!fs::is_directory(base)) {
        return bundle;
    }
    for (const auto& entry : fs::recursive_directory_iterator(base)) {
        if (entry.is_regular_file()) {
            bundleFile(bundle, root, fs::relative(entry.path(), root).generic_string());
        }
    }
    std::sort(bundle.begin(), bundle.end(),
              [](const BundledFile& a, const BundledFile& b) { return a.path < b.path; });
    return bundle;
}

void bundleFile(FileBundle& bundle, const fs::path& root, const std::string& path) {
    bundle.push_back({path, readWhole(root / path)});
}

void writeBundle(const FileBundle& bundle, const fs::path& root, const std::string& last) {
    for (const BundledFile& file : bundle) {
        if (!isSafeBundlePath(file.path)) {
            throw InputError("a received file has the path \"" + file.path +
                             "\", which is not inside the folder it is for; nothing of it "
                             "was written");
        }
    }
    const auto isLast = [&](const BundledFile& file) {
        return !last.empty() && fs::path(file.path).filename() == last;
    };
    for (const bool marker : {false, true}) {
        for (const BundledFile& file : bundle) {
            if (isLast(file) == marker) {
                const fs::path target = root / file.path;
                fs::create_directories(target.parent_path());
                writeFileAtomically(target, file.bytes);
            }
        }
    }
}

std::vector<std::uint8_t> encodeFileBundle(const FileBundle& bundle) {
    ByteWriter out;
    out.u32(kBundleMagic);
    out.varint(bundle.size());
    for (const BundledFile& file : bundle) {
        out.string(file.path);
        out.string(file.bytes);
    }
    return out.take();
}

FileBundle decodeFileBundle(const std::uint8_t* data, std::size_t size, const std::string& source) {
    ByteReader in(data, size, source);
    if (in.u32() != kBundleMagic) {
        throw InputError(source + ": not a bundle of files (bad magic number)");
    }
    const std::uint64_t count = in.bounded(kMaxBundledFiles, "file count");
    FileBundle bundle;
    for (std::uint64_t i = 0; i < count; ++i) {
        BundledFile file;
        file.path = in.string();
        if (!isSafeBundlePath(file.path)) {
            throw InputError(source + ": file " + std::to_string(i) + " has the unsafe path \"" +
                             file.path + "\"");
        }
        file.bytes = in.string();
        if (file.bytes.size() > kMaxBundledFileBytes) {
            throw InputError(source + ": " + file.path + " is too large to be a run's file");
        }
        bundle.push_back(std::move(file));
    }
    if (in.remaining() != 0) {
        throw InputError(source + ": " + std::to_string(in.remaining()) +
                         " bytes after the last file");
    }
    return bundle;
}

}  // namespace calligraphy
