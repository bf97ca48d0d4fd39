package org.traindyn.io;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * A small x–y line chart written as standalone SVG: axes with round-numbered ticks, a grid, named
 * series (polylines or step lines) and a legend. Enough for speed–distance and time–distance
 * diagrams without a charting dependency in the library.
 */
public final class SvgPlot {

    private static final int WIDTH = 960;
    private static final int HEIGHT = 540;
    private static final int LEFT = 70;
    private static final int RIGHT = 20;
    private static final int TOP = 40;
    private static final int BOTTOM = 50;

    private final String title;
    private final String xLabel;
    private final String yLabel;
    private final List<Series> series = new ArrayList<>();
    private double xMin = Double.POSITIVE_INFINITY;
    private double xMax = Double.NEGATIVE_INFINITY;
    private double yMin = 0.0;
    private double yMax = Double.NEGATIVE_INFINITY;

    /**
     * @param title chart title
     * @param xLabel x axis label with unit
     * @param yLabel y axis label with unit
     */
    public SvgPlot(String title, String xLabel, String yLabel) {
        this.title = title;
        this.xLabel = xLabel;
        this.yLabel = yLabel;
    }

    /**
     * Adds a series drawn as a polyline through its points.
     *
     * @param name legend text (empty: no legend entry)
     * @param color SVG colour, e.g. {@code "#1f77b4"}
     * @param x abscissae
     * @param y ordinates, as many as abscissae
     * @return this plot
     */
    public SvgPlot line(String name, String color, double[] x, double[] y) {
        return add(new Series(name, color, x, y, false));
    }

    /**
     * Adds a series drawn as steps: y[i] holds from x[i] to x[i+1] (x has one more entry than y).
     *
     * @param name legend text
     * @param color SVG colour
     * @param x breakpoints, one more than values
     * @param y values between breakpoints
     * @return this plot
     */
    public SvgPlot steps(String name, String color, double[] x, double[] y) {
        if (x.length != y.length + 1) {
            throw new IllegalArgumentException("steps need one more breakpoint than values");
        }
        return add(new Series(name, color, x, y, true));
    }

    private SvgPlot add(Series s) {
        series.add(s);
        for (double v : s.x) {
            xMin = Math.min(xMin, v);
            xMax = Math.max(xMax, v);
        }
        for (double v : s.y) {
            yMin = Math.min(yMin, v);
            yMax = Math.max(yMax, v);
        }
        return this;
    }

    /** @return the chart as an SVG document */
    public String toSvg() {
        if (series.isEmpty()) {
            xMin = 0;
            xMax = 1;
            yMax = 1;
        }
        double[] xt = ticks(xMin, xMax);
        double[] yt = ticks(yMin, yMax * 1.05);
        double x0 = xt[0];
        double x1 = xt[xt.length - 1];
        double y0 = yt[0];
        double y1 = yt[yt.length - 1];
        StringBuilder b = new StringBuilder(8192);
        b.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        b.append(String.format(Locale.ROOT, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\""
                + " viewBox=\"0 0 %d %d\" font-family=\"sans-serif\" font-size=\"12\">\n", WIDTH, HEIGHT, WIDTH, HEIGHT));
        b.append("<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n");
        b.append(String.format(Locale.ROOT, "<text x=\"%d\" y=\"24\" font-size=\"16\">%s</text>\n", LEFT, esc(title)));
        Frame f = new Frame(x0, x1, y0, y1);
        for (double t : xt) {
            double px = f.px(t);
            b.append(String.format(Locale.ROOT, "<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\" stroke=\"#ddd\"/>"
                    + "<text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">%s</text>\n", px, TOP, px, HEIGHT - BOTTOM, px,
                    HEIGHT - BOTTOM + 16, fmt(t)));
        }
        for (double t : yt) {
            double py = f.py(t);
            b.append(String.format(Locale.ROOT, "<line x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" stroke=\"#ddd\"/>"
                    + "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">%s</text>\n", LEFT, py, WIDTH - RIGHT, py, LEFT - 6,
                    py + 4, fmt(t)));
        }
        b.append(String.format(Locale.ROOT, "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"none\""
                + " stroke=\"black\"/>\n", LEFT, TOP, WIDTH - LEFT - RIGHT, HEIGHT - TOP - BOTTOM));
        b.append(String.format(Locale.ROOT, "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">%s</text>\n",
                (LEFT + WIDTH - RIGHT) / 2, HEIGHT - 12, esc(xLabel)));
        b.append(String.format(Locale.ROOT, "<text x=\"16\" y=\"%d\" text-anchor=\"middle\" transform=\"rotate(-90 16 %d)\">"
                + "%s</text>\n", (TOP + HEIGHT - BOTTOM) / 2, (TOP + HEIGHT - BOTTOM) / 2, esc(yLabel)));
        int legendY = TOP + 16;
        for (Series s : series) {
            b.append(path(s, f));
            // A series without a name has no legend entry: many trains drawn alike share one.
            if (s.name.isEmpty()) {
                continue;
            }
            b.append(String.format(Locale.ROOT, "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"%s\""
                    + " stroke-width=\"2\"/><text x=\"%d\" y=\"%d\">%s</text>\n", WIDTH - RIGHT - 200, legendY - 4,
                    WIDTH - RIGHT - 176, legendY - 4, s.color, WIDTH - RIGHT - 170, legendY, esc(s.name)));
            legendY += 16;
        }
        b.append("</svg>\n");
        return b.toString();
    }

    private static String path(Series s, Frame f) {
        StringBuilder p = new StringBuilder(s.x.length * 16);
        p.append("<polyline fill=\"none\" stroke-width=\"1.5\" stroke=\"").append(s.color).append("\" points=\"");
        if (s.steps) {
            for (int i = 0; i < s.y.length; i++) {
                p.append(String.format(Locale.ROOT, "%.1f,%.1f %.1f,%.1f ", f.px(s.x[i]), f.py(s.y[i]),
                        f.px(s.x[i + 1]), f.py(s.y[i])));
            }
        } else {
            double lastX = Double.NaN;
            double lastY = Double.NaN;
            for (int i = 0; i < s.x.length; i++) {
                double px = f.px(s.x[i]);
                double py = f.py(s.y[i]);
                // Thin out points closer than a pixel: long runs have thousands of samples.
                if (i == 0 || i == s.x.length - 1 || Math.abs(px - lastX) >= 0.5 || Math.abs(py - lastY) >= 0.5) {
                    p.append(String.format(Locale.ROOT, "%.1f,%.1f ", px, py));
                    lastX = px;
                    lastY = py;
                }
            }
        }
        p.append("\"/>\n");
        return p.toString();
    }

    /** Round tick values covering [lo, hi]: steps of 1, 2 or 5 × 10^k, about six of them. */
    static double[] ticks(double lo, double hi) {
        if (!(hi > lo)) {
            hi = lo + 1.0;
        }
        double raw = (hi - lo) / 6.0;
        double mag = Math.pow(10, Math.floor(Math.log10(raw)));
        double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
        double start = Math.floor(lo / step) * step;
        int n = (int) Math.ceil((hi - start) / step - 1e-9) + 1;
        double[] t = new double[Math.max(n, 2)];
        for (int i = 0; i < t.length; i++) {
            t[i] = start + i * step;
        }
        return t;
    }

    private static String fmt(double v) {
        return Math.abs(v - Math.rint(v)) < 1e-9 ? String.format(Locale.ROOT, "%.0f", v)
                : String.format(Locale.ROOT, "%.2f", v).replaceAll("0+$", "");
    }

    static String esc(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
    }

    private static final class Series {
        final String name;
        final String color;
        final double[] x;
        final double[] y;
        final boolean steps;

        Series(String name, String color, double[] x, double[] y, boolean steps) {
            if (!steps && x.length != y.length) {
                throw new IllegalArgumentException("series '" + name + "' has " + x.length + " x and " + y.length + " y");
            }
            this.name = name;
            this.color = color;
            this.x = x.clone();
            this.y = y.clone();
            this.steps = steps;
        }
    }

    private static final class Frame {
        final double x0;
        final double x1;
        final double y0;
        final double y1;

        Frame(double x0, double x1, double y0, double y1) {
            this.x0 = x0;
            this.x1 = x1;
            this.y0 = y0;
            this.y1 = y1;
        }

        double px(double x) {
            return LEFT + (x - x0) / (x1 - x0) * (WIDTH - LEFT - RIGHT);
        }

        double py(double y) {
            return HEIGHT - BOTTOM - (y - y0) / (y1 - y0) * (HEIGHT - TOP - BOTTOM);
        }
    }
}
