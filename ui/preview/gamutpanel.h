#pragma once
// The studio's gamut panel: the skin's gamut against sRGB (and the white sheet's), with the
// design's colours on it.

#include "gamutplot.h"

#include <QWidget>

#include <memory>

namespace skinscreen::ui {

class GamutPanel : public QWidget {
    Q_OBJECT
public:
    explicit GamutPanel(QWidget* parent = nullptr);
    void setGamuts(std::shared_ptr<const GamutDescriptor> skin, const QString& skinName,
                   std::shared_ptr<const GamutDescriptor> whiteSheet);
    void setDesignColours(std::vector<Lab> colours);
    QSize sizeHint() const override { return {320, 320}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::shared_ptr<const GamutDescriptor> m_skin, m_white;
    QString m_skinName;
    std::vector<Lab> m_colours;
};

} // namespace skinscreen::ui
