#include "app/window/file_dialog.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <system_error>

namespace farlab::app {

void FileDialog::open(Mode mode, std::string title, std::filesystem::path folder, std::string file_name,
                      std::vector<std::string> extensions) {
  mode_ = mode;
  title_ = std::move(title);
  name_ = std::move(file_name);
  extensions_ = std::move(extensions);
  std::error_code ec;
  if (folder.empty() || !std::filesystem::is_directory(folder, ec)) folder = std::filesystem::current_path(ec);
  enter(std::move(folder));
  open_ = true;
  opened_this_frame_ = true;
}

void FileDialog::enter(std::filesystem::path folder) {
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(folder, ec);
  folder_ = ec ? folder : canonical;
  folder_text_ = folder_.string();
  entries_ = list_directory(folder_, extensions_, &error_);
}

std::optional<std::filesystem::path> FileDialog::draw() {
  if (!open_) return std::nullopt;
  const std::string id = title_ + "##file_dialog";
  if (opened_this_frame_) {
    ImGui::OpenPopup(id.c_str());
    opened_this_frame_ = false;
  }
  std::optional<std::filesystem::path> chosen;
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(viewport->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(620, 460), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(id.c_str(), &open_)) {
    open_ = false;
    return std::nullopt;
  }
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputText("##folder", &folder_text_, ImGuiInputTextFlags_EnterReturnsTrue)) enter(folder_text_);
  const float footer = ImGui::GetFrameHeightWithSpacing() * 2.4f;
  if (ImGui::BeginChild("##entries", ImVec2(0, -footer), true)) {
    if (!error_.empty()) ImGui::TextColored(ImVec4(0.9f, 0.3f, 0.3f, 1), "%s", error_.c_str());
    std::optional<std::filesystem::path> next_folder;
    for (const DirectoryEntry& entry : entries_) {
      const std::string label = entry.directory ? "[" + entry.name + "]" : entry.name;
      const bool selected = !entry.directory && entry.name == name_;
      if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
        if (entry.directory) {
          next_folder = entry.name == ".." ? folder_.parent_path() : folder_ / entry.name;
        } else {
          name_ = entry.name;
          if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) chosen = folder_ / name_;
        }
      }
    }
    if (next_folder) enter(*next_folder);
  }
  ImGui::EndChild();
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("File");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  const bool entered = ImGui::InputText("##name", &name_, ImGuiInputTextFlags_EnterReturnsTrue);
  std::error_code ec;
  const std::filesystem::path target = folder_ / name_;
  const bool exists = !name_.empty() && std::filesystem::exists(target, ec);
  if (mode_ == Mode::Save && exists) {
    ImGui::TextColored(ImVec4(0.95f, 0.7f, 0.2f, 1), "%s exists and will be replaced", name_.c_str());
  } else if (mode_ == Mode::Open && !name_.empty() && !exists) {
    ImGui::TextDisabled("no such file here");
  } else {
    ImGui::TextDisabled("%s", target.string().c_str());
  }
  const bool can_choose = !name_.empty() && (mode_ == Mode::Save || exists);
  ImGui::BeginDisabled(!can_choose);
  if (ImGui::Button(mode_ == Mode::Open ? "Open" : "Save", ImVec2(120, 0)) || (entered && can_choose)) {
    chosen = target;
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(120, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
    open_ = false;
  if (chosen) open_ = false;
  if (!open_) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return chosen;
}

}  // namespace farlab::app
