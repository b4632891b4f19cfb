// Loading an MJCF model so that MuJoCo never opens a file itself: the model
// file and every file it names (<include file>, <mesh file>, <skin file>,
// <hfield file>, <texture file> and its six cube-face files, resolved with
// <compiler meshdir texturedir strippath> as MuJoCo 2.2.2 resolves them)
// are read through the bounded regular-file reader (base/text_file.h) and
// handed to mj_loadXML in a virtual file system (mjVFS). A FIFO, device,
// directory or oversized file is refused by name before anything is read,
// so a model cannot hang hbird or make it read gigabytes.
//
// MuJoCo looks a file up in the VFS by its name without directories and
// opens the real file only if the VFS has none of that name; every name
// the model can ask for is therefore in the VFS. The scan that finds them
// refuses what it cannot read as MuJoCo's XML parser would (a DOCTYPE, an
// unknown entity, an unterminated tag), and any attribute whose name starts
// with "file" on any element is taken as a file, so a reference it missed
// would be one MuJoCo does not read either.
#ifndef HBIRD_PLANT_MJCF_LOADER_H_
#define HBIRD_PLANT_MJCF_LOADER_H_

#include <cstddef>
#include <string>
#include <vector>

#include "hbird/plant/mujoco_handles.h"

namespace hbird {

// Each file a model names, and all of them together, at most this size
// (a detailed mesh is tens of MiB; a texture a few).
inline constexpr std::size_t kMaxModelFileBytes = std::size_t{128} << 20;
inline constexpr std::size_t kMaxModelTotalBytes = std::size_t{512} << 20;

// One file of a model: the path MuJoCo would open and where it was named.
struct MjcfFileReference {
  std::string path;
  std::string named_by;  // "FILE: <texture fileup>", for messages
};

// The files `model_path` names, includes read and scanned recursively, in
// the order MuJoCo reads them (the model file first). Throws ModelError
// (plant.h), one line naming the file.
std::vector<MjcfFileReference> MjcfFiles(const std::string& model_path);

// mj_loadXML through a VFS holding only files read by the bounded reader.
// Throws ModelError, one line starting with the model path.
UniqueMjModel LoadMjcfModel(const std::string& model_path);

}  // namespace hbird

#endif  // HBIRD_PLANT_MJCF_LOADER_H_
