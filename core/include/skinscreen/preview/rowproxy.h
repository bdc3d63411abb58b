#pragma once
// A view-sized copy of an image made as its rows arrive: what the studio shows of a large design
// while it is still decoding (top to bottom, refined as the rows come), so that the window has a
// first look long before the last row of a 48 MP file is read. Each proxy pixel is the area
// average, with premultiplied alpha (transparent pixels do not darken), of the factor × factor
// block of the image under it (cut at the right and bottom edges); rows not yet covered stay
// transparent. Hand-written rather than resampleArea: that needs the whole image.
//
//   RowProxy proxy(width, height, 1024);
//   proxy.addRows(image, y0, y1);   // rows [y0, y1) of `image` are final, in order
//   Image shown = proxy.snapshot(); // the proxy rows complete so far

#include <skinscreen/io/image.h>

#include <vector>

namespace skinscreen {

class RowProxy {
public:
    /// For an image of `width` × `height`, a proxy whose long side is at most `longSide`.
    RowProxy(int width, int height, int longSide);

    int factor() const { return m_factor; }
    int width() const { return m_width; }
    int height() const { return m_height; }
    /// Rows [y0, y1) of `image` (the whole image's buffer, `width` × `height`): the next rows,
    /// in order (y0 is where the last call ended).
    void addRows(const Image& image, int y0, int y1);
    /// The image's rows taken in so far.
    int rowsDone() const { return m_rowsDone; }
    /// The proxy with its complete rows; the rest transparent.
    Image snapshot() const;

private:
    int m_sourceWidth = 0, m_sourceHeight = 0, m_factor = 1, m_width = 0, m_height = 0;
    int m_rowsDone = 0;
    std::vector<double> m_sums; // one proxy row being gathered: premultiplied r, g, b, alpha, count
    Image m_proxy;
};

} // namespace skinscreen
