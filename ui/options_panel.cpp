#include "ui/options_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>
#include <map>

#include "core/pipeline/option_table.h"

namespace triact {

OptionsPanel::OptionsPanel(QWidget* parent) : QWidget(parent) {
  auto* content = new QWidget;
  auto* column = new QVBoxLayout(content);
  std::map<std::string, QFormLayout*> groups;
  std::vector<std::string> order;
  for (const PipelineOptionField& f : pipelineOptionFields()) {
    if (!groups.count(f.group)) {
      auto* box = new QGroupBox(tr(f.group));
      groups[f.group] = new QFormLayout(box);
      column->addWidget(box);
    }
    QWidget* w = nullptr;
    switch (f.kind) {
      case PipelineOptionField::Kind::kInt: {
        auto* spin = new QSpinBox;
        spin->setRange(static_cast<int>(f.min), static_cast<int>(f.max));
        connect(spin, qOverload<int>(&QSpinBox::valueChanged), this, &OptionsPanel::changed);
        w = spin;
        break;
      }
      case PipelineOptionField::Kind::kDouble: {
        auto* spin = new QDoubleSpinBox;
        spin->setRange(f.min, f.max);
        spin->setDecimals(f.max <= 5 ? 3 : 1);
        spin->setSingleStep(f.max <= 5 ? 0.05 : 5.0);
        connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &OptionsPanel::changed);
        w = spin;
        break;
      }
      case PipelineOptionField::Kind::kBool: {
        auto* check = new QCheckBox;
        connect(check, &QCheckBox::toggled, this, &OptionsPanel::changed);
        w = check;
        break;
      }
    }
    w->setObjectName(QString("option-%1").arg(f.flag));
    w->setToolTip(QString("--%1: %2").arg(f.flag, tr(f.help)));
    groups[f.group]->addRow(QString(f.flag), w);
    fields_.push_back(w);
  }
  column->addStretch(1);
  auto* scroll = new QScrollArea;
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  status_ = new QLabel;
  status_->setWordWrap(true);
  auto* defaults = new QPushButton(tr("Defaults"));
  connect(defaults, &QPushButton::clicked, this, [this] { setOptions(PipelineOptions{}); emit optionsChanged(options_); });
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(scroll, 1);
  layout->addWidget(status_);
  layout->addWidget(defaults);
  refresh();
}

void OptionsPanel::setOptions(const PipelineOptions& options) {
  options_ = options;
  refresh();
}

QWidget* OptionsPanel::field(const QString& flag) const {
  const auto& table = pipelineOptionFields();
  for (size_t i = 0; i < table.size(); ++i)
    if (flag == table[i].flag) return fields_[i];
  return nullptr;
}

void OptionsPanel::refresh() {
  refreshing_ = true;
  const auto& table = pipelineOptionFields();
  for (size_t i = 0; i < table.size(); ++i) {
    const double v = table[i].get(options_);
    if (auto* spin = qobject_cast<QSpinBox*>(fields_[i])) spin->setValue(static_cast<int>(v));
    if (auto* spin = qobject_cast<QDoubleSpinBox*>(fields_[i])) spin->setValue(v);
    if (auto* check = qobject_cast<QCheckBox*>(fields_[i])) check->setChecked(v != 0.0);
  }
  refreshing_ = false;
  try {
    options_.check();
    problem_.clear();
  } catch (const std::exception& e) {
    problem_ = QString::fromStdString(e.what());
  }
  status_->setText(problem_.isEmpty() ? tr("The next run uses these options (Run > Run pipeline).")
                                      : tr("<span style='color:#d04040'>%1</span>").arg(problem_.toHtmlEscaped()));
}

void OptionsPanel::changed() {
  if (refreshing_) return;
  const auto& table = pipelineOptionFields();
  for (size_t i = 0; i < table.size(); ++i) {
    double v = 0.0;
    if (auto* spin = qobject_cast<QSpinBox*>(fields_[i])) v = spin->value();
    if (auto* spin = qobject_cast<QDoubleSpinBox*>(fields_[i])) v = spin->value();
    if (auto* check = qobject_cast<QCheckBox*>(fields_[i])) v = check->isChecked() ? 1.0 : 0.0;
    table[i].set(options_, v);
  }
  refresh();
  emit optionsChanged(options_);
}

}  // namespace triact
