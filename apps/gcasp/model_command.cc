// gcasp model upgrade: model folders of an older manifest version rewritten in today's format.
#include "commands.h"
#include "gcasp/core/logging.h"
#include "gcasp/segment/model_upgrade.h"

namespace gcasp {

std::function<int()> RegisterModelCommand(CLI::App& app) {
  app.require_subcommand(1);
  auto models = std::make_shared<std::filesystem::path>();
  CLI::App* upgrade = app.add_subcommand(
      "upgrade", "Rewrite version-1 model folders (libtorch weights.pt) as version 2 (weights.safetensors)");
  upgrade->add_option("--models", *models, "A models root (category folders, segment/) or one model folder")
      ->required();
  return [models, upgrade]() -> int {
    if (!upgrade->parsed()) return 1;
    const ModelUpgradeSummary summary = UpgradeModelFolders(*models);
    LOG(INFO) << "model upgrade: " << summary.upgraded.size() << " folder(s) upgraded, " << summary.current.size()
              << " already current, under " << models->string();
    return 0;
  };
}

}  // namespace gcasp
