#pragma once
// The run's options, editable: one field per entry of core/pipeline/option_table.h (the
// same flags as `triact run`), grouped, with the flag and its help as tooltip. Edits go
// straight into a PipelineOptions (what Run > Run pipeline uses next); a value that
// PipelineOptions::check() refuses is shown with the reason. Defaults puts them all back.

#include <QWidget>
#include <vector>

#include "core/pipeline/run_controller.h"

class QLabel;

namespace triact {

class OptionsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit OptionsPanel(QWidget* parent = nullptr);

  void setOptions(const PipelineOptions& options);
  const PipelineOptions& options() const { return options_; }
  // Whether options() passes PipelineOptions::check(); why not is problem().
  bool isValid() const { return problem_.isEmpty(); }
  const QString& problem() const { return problem_; }
  // The field of flag `flag` (QSpinBox, QDoubleSpinBox or QCheckBox), or nullptr.
  QWidget* field(const QString& flag) const;

 signals:
  void optionsChanged(const PipelineOptions& options);

 private:
  void refresh();
  void changed();

  PipelineOptions options_;
  QString problem_;
  std::vector<QWidget*> fields_;  // one per pipelineOptionFields() entry
  QLabel* status_;
  bool refreshing_ = false;
};

}  // namespace triact
