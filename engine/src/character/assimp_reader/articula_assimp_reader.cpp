// articula-assimp-reader FILE: reads an OBJ / FBX / DAE with Debian's Assimp and writes the
// reply (articula/character/assimp_reply.hpp) on its standard output, then ends with _exit.
// articula runs it as a child (character/assimp_mesh.hpp) so that a crash or a hang inside
// Assimp costs this process, not articula's. It checks nothing it does not need to: the
// parent checks every number it sends.
//
// Exit 0: a reply was written (a mesh or a failure). 2: usage. 3: the reply could not be
// written. A signal: Assimp crashed (the parent says so).
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <assimp/Importer.hpp>
#include <cerrno>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "articula/character/assimp_reply.hpp"

using namespace articula::character;

// Under a sanitizer a crash inside Assimp should stay a crash (the signal the parent reports),
// not the sanitizer's report and exit code; the environment's options still win.
extern "C" const char* __asan_default_options() {
    return "handle_segv=0:handle_sigbus=0:handle_sigfpe=0:handle_sigill=0:handle_abort=0";
}
extern "C" const char* __ubsan_default_options() {
    return "handle_segv=0:handle_sigbus=0:handle_sigfpe=0:handle_sigill=0:handle_abort=0";
}

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || \
    __has_feature(thread_sanitizer)
#define ARTICULA_SHADOW_MEMORY 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ARTICULA_SHADOW_MEMORY 1
#endif

namespace {

struct Failure {
    std::string reason;
};

// The address space Assimp may use: 4 GiB plus 32 times the file. A hostile file that makes
// Assimp allocate without end then fails here (std::bad_alloc, or a crash) instead of taking
// the machine's memory. Not under a sanitizer, whose shadow memory is terabytes of address space.
void limitMemory(const char* path) {
#ifndef ARTICULA_SHADOW_MEMORY
    struct stat st {};
    const std::uint64_t file = ::stat(path, &st) == 0 ? std::uint64_t(st.st_size) : 0;
    const rlim_t limit = rlim_t((std::uint64_t(4) << 30) + 32 * file);
    const rlimit wanted{limit, limit};
    ::setrlimit(RLIMIT_AS, &wanted);
#else
    (void)path;
#endif
}

CharacterMesh readScene(const char* path) {
    Assimp::Importer importer;
    // Lines and points are dropped; only triangles matter here.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                aiPrimitiveType_LINE | aiPrimitiveType_POINT);
    const aiScene* scene =
        importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                    aiProcess_PreTransformVertices | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode)
        throw Failure{std::string("cannot read the mesh: ") + importer.GetErrorString()};
    CharacterMesh mesh;
    std::size_t vertices = 0, triangles = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* in = scene->mMeshes[m];
        if (!(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        vertices += in->mNumVertices;
        if (vertices > kMaxCharacterVertices)
            throw Failure{"more than " + std::to_string(kMaxCharacterVertices) + " vertices"};
        CharacterPrimitive p;
        p.mesh = int(m);
        p.name = in->mName.C_Str();
        if (in->mMaterialIndex < scene->mNumMaterials) {
            aiString name;
            if (scene->mMaterials[in->mMaterialIndex]->Get(AI_MATKEY_NAME, name) == AI_SUCCESS)
                p.material = name.C_Str();
            p.materialIndex = int(in->mMaterialIndex);
        }
        p.positions.resize(in->mNumVertices);
        for (unsigned k = 0; k < in->mNumVertices; ++k)
            p.positions[k] = {in->mVertices[k].x, in->mVertices[k].y, in->mVertices[k].z};
        if (in->mTextureCoords[0]) {
            p.uv.resize(in->mNumVertices);
            for (unsigned k = 0; k < in->mNumVertices; ++k)
                p.uv[k] = {in->mTextureCoords[0][k].x, in->mTextureCoords[0][k].y};
        }
        for (unsigned f = 0; f < in->mNumFaces; ++f) {
            const aiFace& face = in->mFaces[f];
            if (face.mNumIndices != 3) continue;
            if (++triangles > kMaxCharacterTriangles)
                throw Failure{"more than " + std::to_string(kMaxCharacterTriangles) + " triangles"};
            p.triangles.insert(p.triangles.end(), face.mIndices, face.mIndices + 3);
        }
        if (p.triangles.empty()) continue;
        if (mesh.primitives.size() == kMaxAssimpMeshes)
            throw Failure{"more than " + std::to_string(kMaxAssimpMeshes) +
                          " meshes with triangles"};
        mesh.primitives.push_back(std::move(p));
    }
    return mesh;
}

bool writeAll(int fd, const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += std::size_t(n);
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr,
                     "usage: articula-assimp-reader FILE\n"
                     "Reads an OBJ, FBX or DAE with Assimp and writes the mesh on stdout in\n"
                     "articula's reply format (articula/character/assimp_reply.hpp). articula\n"
                     "runs it itself; there is no need to run it by hand.\n");
        return 2;
    }
    // The reply goes where stdout went; stdout itself becomes /dev/null, so nothing Assimp
    // prints can get into the reply.
    const int reply = ::dup(1);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (reply < 0 || null < 0 || ::dup2(null, 1) < 0) _exit(3);
    ::close(null);
    limitMemory(argv[1]);
    std::string out;
    try {
        out = encodeAssimpMesh(readScene(argv[1]));
    } catch (const Failure& f) {
        out = encodeAssimpFailure(f.reason);
    } catch (const std::bad_alloc&) {
        out = encodeAssimpFailure("Assimp ran out of memory reading it");
    } catch (const std::exception& e) {
        out = encodeAssimpFailure(std::string("Assimp failed reading it: ") + e.what());
    }
    _exit(writeAll(reply, out) ? 0 : 3);
}
