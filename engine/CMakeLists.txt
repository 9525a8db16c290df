# The engine, one static library per concept (docs/ARCHITECTURE.md). The links below are the
# only dependencies a module may have; tests/architecture_test.sh checks the includes against
# the same table. No GL, no ImGui, no GLFW anywhere but render/ (GL and EGL only).
function(articula_module name)
  cmake_parse_arguments(M "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(articula_${name} STATIC ${sources})
  target_include_directories(articula_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/${name})
  target_link_libraries(articula_${name} PUBLIC nlohmann_json::nlohmann_json glm::glm)
  foreach(dep ${M_DEPENDS})
    target_link_libraries(articula_${name} PUBLIC articula_${dep})
  endforeach()
endfunction()

articula_module(io)
articula_module(surface)
articula_module(head DEPENDS surface)
# The mouth probes' sines and cosines (articula/head/probe_trig.hpp): SLEEF, one kernel file
# per instruction set, the widest the CPU has picked at run time.
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
target_link_libraries(articula_head PRIVATE PkgConfig::SLEEF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(src/head/probe_trig_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mfma")
  set_source_files_properties(src/head/probe_trig_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mfma")
endif()
articula_module(library DEPENDS head io)
# Sound in memory and in files: libsndfile reads and writes them, libsamplerate converts rates,
# FFTW3 gives the spectra the aligner compares.
articula_module(audio DEPENDS io)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3f)
target_link_libraries(articula_audio PRIVATE PkgConfig::SNDFILE PkgConfig::SAMPLERATE
  PkgConfig::FFTW3)
# Speech synthesis with eSpeak NG (voice/espeak_synth.hpp), optional: without it the module
# is a stub whose synthesize() throws and espeakAvailable() is false.
pkg_check_modules(ESPEAK QUIET IMPORTED_TARGET espeak-ng)
option(ARTICULA_WITH_ESPEAK "Synthesise speech with eSpeak NG (libespeak-ng-dev)" ${ESPEAK_FOUND})
articula_module(voice DEPENDS audio io)
if(ARTICULA_WITH_ESPEAK)
  if(NOT ESPEAK_FOUND)
    message(FATAL_ERROR "ARTICULA_WITH_ESPEAK is ON but pkg-config finds no espeak-ng "
      "(install libespeak-ng-dev, or configure with -DARTICULA_WITH_ESPEAK=OFF)")
  endif()
  target_link_libraries(articula_voice PRIVATE PkgConfig::ESPEAK)
  target_compile_definitions(articula_voice PRIVATE ARTICULA_HAVE_ESPEAK=1)
else()
  target_compile_definitions(articula_voice PRIVATE ARTICULA_HAVE_ESPEAK=0)
endif()
articula_module(speech DEPENDS voice audio head io)
# Rhubarb XML cue files (speech/cue_reader.hpp).
find_package(pugixml REQUIRED)
target_link_libraries(articula_speech PRIVATE pugixml::pugixml)
articula_module(editing DEPENDS character library speech head surface io)
# Files other tools read: glTF 2.0 (Debian's header-only tinygltf, PNG through the system stb)
# and OBJ.
articula_module(exchange DEPENDS speech head surface io)
target_include_directories(articula_exchange PRIVATE /usr/include/stb)
target_link_libraries(articula_exchange PRIVATE stb)
# tinygltf's one compiled copy is third-party code: under the sanitizers its few huge
# functions took over 15 minutes to compile (36 s uninstrumented), so it is left
# uninstrumented; the module's own files keep the sanitizers.
if(ARTICULA_SANITIZE OR ARTICULA_FUZZ)
  set_source_files_properties(src/exchange/tinygltf_implementation.cpp PROPERTIES
    COMPILE_OPTIONS "-fno-sanitize=all")
endif()
target_compile_definitions(articula_library PRIVATE
  ARTICULA_SOURCE_POSES="${ARTICULA_SOURCE_POSES}")
# Forced alignment of a recording to its transcript (align/forced_alignment.hpp), takes.
articula_module(align DEPENDS speech voice audio head io)
# Phone-level alignment of English with PocketSphinx (align/pocketsphinx_alignment.hpp),
# optional: without it English is aligned with eSpeak NG + DTW like every other language.
# (Not an imported target: Debian's pocketsphinx.pc names /usr/include/sphinxbase, which
# libsphinxbase-dev does not install; only the include directories that exist are used.)
pkg_check_modules(POCKETSPHINX QUIET pocketsphinx)
option(ARTICULA_WITH_POCKETSPHINX
  "Align English with PocketSphinx (libpocketsphinx-dev, pocketsphinx-en-us)" ${POCKETSPHINX_FOUND})
if(ARTICULA_WITH_POCKETSPHINX)
  if(NOT POCKETSPHINX_FOUND)
    message(FATAL_ERROR "ARTICULA_WITH_POCKETSPHINX is ON but pkg-config finds no pocketsphinx "
      "(install libpocketsphinx-dev, or configure with -DARTICULA_WITH_POCKETSPHINX=OFF)")
  endif()
  pkg_get_variable(POCKETSPHINX_MODELDIR pocketsphinx modeldir)
  foreach(dir ${POCKETSPHINX_INCLUDE_DIRS})
    if(EXISTS ${dir})
      target_include_directories(articula_align SYSTEM PRIVATE ${dir})
    endif()
  endforeach()
  target_link_libraries(articula_align PRIVATE ${POCKETSPHINX_LINK_LIBRARIES})
  target_compile_definitions(articula_align PRIVATE ARTICULA_HAVE_POCKETSPHINX=1
    ARTICULA_POCKETSPHINX_MODELDIR="${POCKETSPHINX_MODELDIR}")
else()
  target_compile_definitions(articula_align PRIVATE ARTICULA_HAVE_POCKETSPHINX=0)
endif()

# The user's character (character/): fitted, bound and deformed. Assimp reads OBJ, FBX and DAE;
# Eigen solves the fit's least squares.
articula_module(character DEPENDS exchange speech library head surface io)
find_package(assimp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
target_link_libraries(articula_character PRIVATE Eigen3::Eigen)
# Assimp runs in a process of its own (character/assimp_mesh.hpp): articula-assimp-reader reads
# the file and sends the mesh back on a pipe (character/assimp_reply.hpp), so a crash inside
# Assimp is an error about the file. Everything that links the character module gets it built;
# its build-tree path is baked in for the programs and tests run from the build tree.
add_executable(articula-assimp-reader src/character/assimp_reader/articula_assimp_reader.cpp
  src/character/assimp_reply.cpp)
target_include_directories(articula-assimp-reader PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(articula-assimp-reader PRIVATE assimp::assimp glm::glm)
add_dependencies(articula_character articula-assimp-reader)
target_compile_definitions(articula_character PRIVATE
  ARTICULA_ASSIMP_READER_BUILD_PATH="$<TARGET_FILE:articula-assimp-reader>")
# Its glTF / GLB / VRM are read decoded: Debian's meshoptimizer for EXT_meshopt_compression,
# draco for KHR_draco_mesh_compression (character/gltf_document.hpp).
find_package(meshoptimizer REQUIRED)
find_package(draco REQUIRED)
target_link_libraries(articula_character PRIVATE meshoptimizer::meshoptimizer draco::draco)

# Everything the programs and tests use, in one name.
add_library(articula_engine INTERFACE)
target_link_libraries(articula_engine INTERFACE articula_character articula_align articula_exchange
  articula_editing articula_library articula_speech articula_voice articula_audio articula_head
  articula_surface articula_io)

# The renderer: OpenGL 3.3 core, offscreen (EGL surfaceless) or into any current context.
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OPENGL REQUIRED IMPORTED_TARGET opengl)
# Captions and labels: FreeType reads the fonts ($ARTICULA_FONT may be any file).
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
# A character's textures: WebP (EXT_texture_webp) through libwebp; PNG and JPEG through stb.
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/src/*.cpp)
add_library(articula_render STATIC ${RENDER_SOURCES})
target_include_directories(articula_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/render/include
  /usr/include/stb)
# The user's character as a scene (character_scene.hpp): render sits above character.
target_link_libraries(articula_render PUBLIC articula_character articula_speech articula_head
  articula_surface articula_io PkgConfig::OPENGL
  PRIVATE PkgConfig::EGL PkgConfig::FREETYPE PkgConfig::WEBP stb)
# A character's parts that never bend are drawn simplified (meshoptimizer, as character/ uses).
target_link_libraries(articula_render PRIVATE meshoptimizer::meshoptimizer)
