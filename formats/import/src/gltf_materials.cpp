#include "gltf_materials.h"

#include <map>

#include "image_bytes.h"

namespace shardkit::io::detail {
namespace {

// The Model image for glTF image `index`, added on first use; -1 when it cannot be kept.
int use_image(const tinygltf::Model& gltf, int index, const std::string& file, Model& model,
              std::map<int, int>& kept) {
  auto known = kept.find(index);
  if (known != kept.end()) return known->second;
  int& slot = kept[index];
  slot = -1;
  if (index < 0 || std::size_t(index) >= gltf.images.size()) return slot;
  const tinygltf::Image& source = gltf.images[index];
  std::string label = source.name.empty() ? (source.uri.empty() ? std::to_string(index) : source.uri)
                                          : source.name;
  Image image;
  image.bytes.assign(source.image.begin(), source.image.end());
  if (image.bytes.empty()) {
    model.warnings.push_back(file + ": image " + label + " could not be read; texture dropped");
    return slot;
  }
  image.mime_type = image_mime_type(image.bytes);
  if (image.mime_type.empty()) {
    model.warnings.push_back(file + ": image " + label + " is neither PNG nor JPEG; texture dropped");
    return slot;
  }
  image.name = source.name;
  model.images.push_back(std::move(image));
  slot = static_cast<int>(model.images.size() - 1);
  return slot;
}

double factor(const std::vector<double>& v, std::size_t i, double fallback) {
  return i < v.size() ? v[i] : fallback;
}

}  // namespace

void convert_gltf_materials(const tinygltf::Model& gltf, const std::string& file, Model& model) {
  std::map<int, int> kept;  // glTF image -> Model image
  for (const tinygltf::Material& m : gltf.materials) {
    const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    Material out;
    out.name = m.name;
    for (std::size_t i = 0; i < 4; ++i) out.base_color[i] = factor(pbr.baseColorFactor, i, 1.0);
    out.metallic = pbr.metallicFactor;    // tinygltf fills glTF's default, 1
    out.roughness = pbr.roughnessFactor;  // likewise 1
    out.double_sided = m.doubleSided;
    int texture = pbr.baseColorTexture.index;
    if (texture >= 0 && std::size_t(texture) < gltf.textures.size()) {
      out.base_color_image = use_image(gltf, gltf.textures[texture].source, file, model, kept);
    }
    model.materials.push_back(std::move(out));
  }
}

int base_color_texcoord(const tinygltf::Model& gltf, int material) {
  if (material < 0 || std::size_t(material) >= gltf.materials.size()) return 0;
  const tinygltf::TextureInfo& info = gltf.materials[material].pbrMetallicRoughness.baseColorTexture;
  return info.index >= 0 ? info.texCoord : 0;
}

}  // namespace shardkit::io::detail
