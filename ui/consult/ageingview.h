#pragma once
// The ageing view of the canvas: today's prediction beside the same tattoo in N years, with the
// details at risk marked on the aged one (a box and its width in mm).

#include <skinscreen/ageing/ageing.h>

#include <QImage>
#include <QWidget>

namespace skinscreen::ui {

class AgeingView : public QWidget {
    Q_OBJECT
public:
    explicit AgeingView(QWidget* parent = nullptr);
    /// Today's and the aged prediction (the same size), the details at risk in their pixels, the age.
    void setImages(const QImage& today, const QImage& aged, std::vector<DetailAtRisk> atRisk, double years);
    void setMessage(const QString& text);
    const QImage& aged() const { return m_aged; }
    const QImage& today() const { return m_today; }
    const std::vector<DetailAtRisk>& atRisk() const { return m_risks; }
    QSize sizeHint() const override { return {900, 600}; }

protected:
    void paintEvent(QPaintEvent*) override;

private:
    QImage m_today, m_aged;
    std::vector<DetailAtRisk> m_risks;
    double m_years = 0;
    QString m_message;
};

} // namespace skinscreen::ui
