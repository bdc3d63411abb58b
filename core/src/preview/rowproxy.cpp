#include <skinscreen/preview/rowproxy.h>

#include <algorithm>
#include <cmath>

namespace skinscreen {

RowProxy::RowProxy(int width, int height, int longSide)
    : m_sourceWidth(std::max(0, width)), m_sourceHeight(std::max(0, height)) {
    const int side = std::max(m_sourceWidth, m_sourceHeight);
    m_factor = std::max(1, (side + std::max(1, longSide) - 1) / std::max(1, longSide));
    m_width = (m_sourceWidth + m_factor - 1) / m_factor;
    m_height = (m_sourceHeight + m_factor - 1) / m_factor;
    m_proxy = Image::filled(m_width, m_height, 0, 0, 0, 0);
    m_sums.assign(std::size_t(m_width) * 5, 0.0);
}

void RowProxy::addRows(const Image& image, int y0, int y1) {
    if (image.width != m_sourceWidth || image.height != m_sourceHeight) return;
    y0 = std::max(y0, m_rowsDone);
    y1 = std::min(y1, m_sourceHeight);
    for (int y = y0; y < y1; ++y) {
        const float* row = image.pixel(0, y);
        for (int x = 0; x < m_sourceWidth; ++x) {
            const float* p = row + std::size_t(x) * 4;
            const double a = std::isfinite(p[3]) ? std::clamp(p[3], 0.f, 1.f) : 0.0;
            double* s = m_sums.data() + std::size_t(x / m_factor) * 5;
            for (int c = 0; c < 3; ++c) s[c] += a * (std::isfinite(p[c]) ? std::clamp(p[c], 0.f, 1.f) : 0.f);
            s[3] += a;
            s[4] += 1;
        }
        // The last image row of a proxy row (or of the image): the proxy row is complete.
        if ((y + 1) % m_factor == 0 || y + 1 == m_sourceHeight) {
            float* out = m_proxy.pixel(0, y / m_factor);
            for (int x = 0; x < m_width; ++x) {
                const double* s = m_sums.data() + std::size_t(x) * 5;
                for (int c = 0; c < 3; ++c) out[x * 4 + c] = s[3] > 0 ? float(s[c] / s[3]) : 0.f;
                out[x * 4 + 3] = s[4] > 0 ? float(s[3] / s[4]) : 0.f;
            }
            std::fill(m_sums.begin(), m_sums.end(), 0.0);
        }
        m_rowsDone = y + 1;
    }
}

Image RowProxy::snapshot() const { return m_proxy; }

} // namespace skinscreen
