#pragma once
// Shows one image scaled to fit, with a caption; used for "original" and "predicted".

#include <QImage>
#include <QWidget>

namespace skinscreen::ui {

class ImageView : public QWidget {
    Q_OBJECT
public:
    explicit ImageView(const QString& caption, QWidget* parent = nullptr);

    void setImage(const QImage& image);
    const QImage& image() const { return m_image; }
    void setCaption(const QString& caption);
    void setBackground(const QColor& colour);

    QSize sizeHint() const override { return {480, 360}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QImage m_image;
    QString m_caption;
    QColor m_background;
};

} // namespace skinscreen::ui
