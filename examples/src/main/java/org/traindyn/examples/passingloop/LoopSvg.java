package org.traindyn.examples.passingloop;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.traindyn.examples.casestudy.NetworkSvg;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.Signal;

/**
 * Draws a snapshot of the passing-loop line as SVG: the whole line, then the loop and both stations
 * enlarged, each with its tracks, the stretches reserved for each train, the trains (drawn along their
 * tracks from head to tail and coloured as the case study colours them: blue braking, green accelerating
 * or holding speed, grey standing) and every signal with its aspect. Distances across the tracks are
 * drawn larger than along them, so that the loop's two tracks can be told apart.
 */
public final class LoopSvg {

    /** Colour of a signal showing green. */
    public static final String SIGNAL_GREEN = "#1a9641";
    /** Colour of a signal showing red. */
    public static final String SIGNAL_RED = "#d7191c";
    /** Colour of track reserved for an eastbound train. */
    public static final String RESERVED_EAST = "#f2c14e";
    /** Colour of track reserved for a westbound train. */
    public static final String RESERVED_WEST = "#c39bd3";
    private static final double WIDTH = 1400.0;
    private static final double MARGIN = 50.0;

    private LoopSvg() {
    }

    /**
     * @param line the network
     * @param snap the state at one moment
     * @return a standalone SVG document
     */
    public static String render(LoopLine line, LoopSnapshot snap) {
        double inner = WIDTH - 2 * MARGIN;
        double half = (inner - 20) / 2;
        Panel overview = new Panel("overview", "The whole line (22 km)", -200, LoopLine.LENGTH_M + 200, MARGIN, 70, inner,
                0.8, false);
        Panel loop = new Panel("loop", "The passing loop", LoopLine.LOOP_WEST_M - 150, LoopLine.LOOP_EAST_M + 150, MARGIN,
                190, inner, 3.0, true);
        Panel west = new Panel("west", "Station West", -50, LoopLine.WEST_THROAT_M + 350, MARGIN, 440, half, 2.0, true);
        Panel east = new Panel("east", "Station East", LoopLine.EAST_THROAT_M - 350, LoopLine.LENGTH_M + 50,
                MARGIN + half + 20, 440, half, 2.0, true);
        double height = 700;
        StringBuilder b = new StringBuilder(32768);
        b.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        b.append(String.format(Locale.ROOT, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\""
                + " viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\" font-size=\"12\">\n", WIDTH, height, WIDTH, height));
        b.append("<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n");
        b.append(String.format(Locale.ROOT, "<text x=\"%.0f\" y=\"26\" font-size=\"18\">Passing loop at t = %s (%.0f s)"
                + "</text>\n", MARGIN, LoopTables.clock(snap.timeS()), snap.timeS()));
        b.append(String.format(Locale.ROOT, "<text id=\"caption\" x=\"%.0f\" y=\"46\" font-size=\"14\" fill=\"#333\">%s"
                + "</text>\n", MARGIN, esc(snap.caption())));
        for (Panel p : new Panel[] {overview, loop, west, east}) {
            panel(b, line, snap, p);
        }
        legend(b, height - 50);
        b.append("</svg>\n");
        return b.toString();
    }

    private static void panel(StringBuilder b, LoopLine line, LoopSnapshot snap, Panel f) {
        b.append(String.format(Locale.ROOT, "<g id=\"%s\"><defs><clipPath id=\"%s-clip\"><rect x=\"%.0f\" y=\"%.0f\""
                + " width=\"%.0f\" height=\"%.0f\"/></clipPath></defs>\n", f.id, f.id, f.left, f.top, f.width, f.height));
        b.append(String.format(Locale.ROOT, "<rect x=\"%.0f\" y=\"%.0f\" width=\"%.0f\" height=\"%.0f\" fill=\"#fafafa\""
                + " stroke=\"#bbb\"/><text x=\"%.0f\" y=\"%.0f\" fill=\"#555\">%s</text>\n", f.left, f.top, f.width,
                f.height, f.left + 6, f.top + 15, esc(f.title)));
        b.append(String.format(Locale.ROOT, "<g clip-path=\"url(#%s-clip)\">\n", f.id));
        for (LoopSnapshot.Reserved r : snap.reservations()) {
            boolean eastbound = r.owner.startsWith("E");
            b.append(polyline(f, part(r.track.shape(), r.loM, r.hiM), eastbound ? RESERVED_EAST : RESERVED_WEST,
                    f.detail ? 9.0 : 5.0, String.format(Locale.ROOT, " class=\"reservation\" data-owner=\"%s\""
                            + " data-track=\"%s\" opacity=\"0.8\"", esc(r.owner), esc(r.track.id()))));
        }
        for (RailwayTrack t : line.network().tracks()) {
            b.append(polyline(f, t.shape().points(), "#333333", f.detail ? 2.0 : 1.5, f.detail
                    ? " class=\"track\" data-track=\"" + esc(t.id()) + "\"" : ""));
        }
        if (f.detail) {
            trackLabels(b, line, f);
        }
        for (LoopSnapshot.Body body : snap.bodies()) {
            train(b, f, body);
        }
        for (LoopSnapshot.Aspect a : snap.signals()) {
            signal(b, f, a);
        }
        b.append("</g></g>\n");
    }

    private static void trackLabels(StringBuilder b, LoopLine line, Panel f) {
        for (RailwayTrack t : line.network().tracks()) {
            // Label each track once, at the middle of the part of it that the panel shows.
            double lo = Math.max(f.x0, t.shape().points().get(0).x());
            double hi = Math.min(f.x1, t.shape().points().get(t.shape().points().size() - 1).x());
            if (hi - lo < 150) {
                continue;
            }
            double mid = (lo + hi) / 2;
            double offset = offsetAtX(t, mid);
            ShapePolyLine.Point p = t.pointAt(offset);
            boolean below = p.y() < 0 || (p.y() == 0 && t != line.loopMain());
            b.append(String.format(Locale.ROOT, "<text x=\"%.1f\" y=\"%.1f\" fill=\"#777\" text-anchor=\"middle\">%s"
                    + "</text>\n", f.px(p.x()), f.py(p.y()) + (below ? 32 : -22), esc(t.id())));
        }
    }

    /** A train's body along its tracks, with its name, direction and speed beside its head. */
    private static void train(StringBuilder b, Panel f, LoopSnapshot.Body t) {
        StringBuilder pts = new StringBuilder();
        for (double[] p : t.points) {
            pts.append(String.format(Locale.ROOT, "%.1f,%.1f ", f.px(p[0]), f.py(p[1])));
        }
        String color = NetworkSvg.colorOf(t.mode);
        b.append(String.format(Locale.ROOT, "<polyline class=\"train\" data-train=\"%s\" data-mode=\"%s\"%s fill=\"none\""
                + " stroke=\"%s\" stroke-width=\"%.0f\" stroke-linecap=\"round\" points=\"%s\"/>\n", esc(t.name), t.mode,
                t.waiting ? " data-waiting=\"true\"" : "", color, f.detail ? 7.0 : 6.0, pts.toString().trim()));
        double[] head = t.points.get(0);
        String label = t.eastbound ? String.format(Locale.ROOT, "%s \u2192 %.0f km/h", t.name, t.speedKmh)
                : String.format(Locale.ROOT, "\u2190 %s %.0f km/h", t.name, t.speedKmh);
        double dy = f.detail ? (t.eastbound ? 46 : -34) : (t.eastbound ? 18 : -10);
        b.append(String.format(Locale.ROOT, "<text class=\"label\" x=\"%.1f\" y=\"%.1f\" fill=\"%s\" font-weight=\"bold\""
                + " text-anchor=\"%s\">%s</text>\n", f.px(head[0]), f.py(head[1]) + dy, color,
                t.eastbound ? "end" : "start", esc(label)));
    }

    /**
     * A signal: a lamp on a short post on the right of the track as seen in its direction of travel,
     * red or green; in the detail panels with its id. Each signal is drawn with class {@code signal} once,
     * in the detail panel that shows it; the overview has only small lamps.
     */
    private static void signal(StringBuilder b, Panel f, LoopSnapshot.Aspect a) {
        Signal s = a.signal;
        ShapePolyLine.Point p = s.track().pointAt(s.offsetM());
        if (f.detail && (p.x() < f.x0 || p.x() > f.x1)) {
            return;
        }
        double sign = s.direction() == Direction.FORWARD ? 1.0 : -1.0;
        ShapePolyLine.Point q = s.track().pointAt(Math.max(0.0, Math.min(s.track().length(), s.offsetM() + sign)));
        double ux = f.px(q.x()) - f.px(p.x());
        double uy = f.py(q.y()) - f.py(p.y());
        double n = Math.hypot(ux, uy);
        ux /= n;
        uy /= n;
        if (s.direction() == Direction.BACKWARD && n == 0) {
            ux = -1;
        }
        // Right of the direction of travel on screen (y grows downwards): the travel vector turned by +90°.
        double rx = -uy;
        double ry = ux;
        double post = f.detail ? 14.0 : 6.0;
        double x = f.px(p.x());
        double y = f.py(p.y());
        double lx = x + rx * post;
        double ly = y + ry * post;
        String color = a.green ? SIGNAL_GREEN : SIGNAL_RED;
        String aspect = a.green ? "green" : "red";
        if (!f.detail) {
            b.append(String.format(Locale.ROOT, "<circle class=\"signal-overview\" data-signal=\"%s\" cx=\"%.1f\""
                    + " cy=\"%.1f\" r=\"2.5\" fill=\"%s\"/>\n", esc(s.id()), lx, ly, color));
            return;
        }
        b.append(String.format(Locale.ROOT, "<g class=\"signal\" data-signal=\"%s\" data-aspect=\"%s\""
                + " data-direction=\"%s\" data-track=\"%s\">", esc(s.id()), aspect,
                s.direction() == Direction.FORWARD ? "east" : "west", esc(s.track().id())));
        b.append(String.format(Locale.ROOT, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#222\""
                + " stroke-width=\"1.5\"/>", x + rx * 3, y + ry * 3, lx, ly));
        b.append(String.format(Locale.ROOT, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5.5\" fill=\"%s\" stroke=\"#222\""
                + " stroke-width=\"1\"/>", lx, ly, color));
        b.append(String.format(Locale.ROOT, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" text-anchor=\"middle\">%s</text>",
                lx + rx * 14, ly + ry * 14 + 4, esc(s.id())));
        b.append("</g>\n");
    }

    private static void legend(StringBuilder b, double y) {
        String[][] lines = {{NetworkSvg.BLUE, "train braking"}, {NetworkSvg.GREEN, "accelerating or at constant speed"},
            {NetworkSvg.GREY, "standing"}, {RESERVED_EAST, "reserved for an eastbound train"},
            {RESERVED_WEST, "reserved for a westbound train"}};
        double x = MARGIN;
        for (String[] it : lines) {
            b.append(String.format(Locale.ROOT, "<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" stroke=\"%s\""
                    + " stroke-width=\"7\"/><text x=\"%.0f\" y=\"%.0f\">%s</text>\n", x, y, x + 28, y, it[0], x + 34, y + 4,
                    it[1]));
            x += 262;
        }
        b.append(String.format(Locale.ROOT, "<circle cx=\"%.0f\" cy=\"%.0f\" r=\"5.5\" fill=\"%s\" stroke=\"#222\"/>"
                + "<circle cx=\"%.0f\" cy=\"%.0f\" r=\"5.5\" fill=\"%s\" stroke=\"#222\"/><text x=\"%.0f\" y=\"%.0f\">signal:"
                + " green where the block beyond it is reserved for the train approaching it, red otherwise; it stands on"
                + " the right of the track in its direction of travel</text>\n", MARGIN + 6, y + 26, SIGNAL_GREEN,
                MARGIN + 22, y + 26, SIGNAL_RED, MARGIN + 34, y + 30));
    }

    /** The points of a track's shape between two offsets, m. */
    private static List<ShapePolyLine.Point> part(ShapePolyLine shape, double loM, double hiM) {
        List<ShapePolyLine.Point> pts = shape.points();
        List<ShapePolyLine.Point> out = new ArrayList<>();
        out.add(shape.pointAt(loM));
        double s = 0;
        for (int i = 1; i < pts.size(); i++) {
            s += Math.hypot(pts.get(i).x() - pts.get(i - 1).x(), pts.get(i).y() - pts.get(i - 1).y());
            if (s > loM && s < hiM) {
                out.add(pts.get(i));
            }
        }
        out.add(shape.pointAt(hiM));
        return out;
    }

    /** The offset on a track whose point has a given x (tracks run west to east), by bisection. */
    private static double offsetAtX(RailwayTrack t, double x) {
        double lo = 0;
        double hi = t.length();
        for (int i = 0; i < 60; i++) {
            double mid = (lo + hi) / 2;
            if (t.pointAt(mid).x() < x) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    private static String polyline(Panel f, List<ShapePolyLine.Point> points, String color, double width, String attrs) {
        StringBuilder p = new StringBuilder();
        for (ShapePolyLine.Point q : points) {
            p.append(String.format(Locale.ROOT, "%.1f,%.1f ", f.px(q.x()), f.py(q.y())));
        }
        return String.format(Locale.ROOT, "<polyline%s fill=\"none\" stroke=\"%s\" stroke-width=\"%.1f\""
                + " stroke-linecap=\"butt\" points=\"%s\"/>\n", attrs, color, width, p.toString().trim());
    }

    private static String esc(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
    }

    /** A part of the line drawn in a box: metres to pixels, x along the line, y (north up) enlarged. */
    private static final class Panel {
        /** The lowest and highest y of the tracks, m. */
        private static final double Y_MIN_M = -LoopLine.STATION_SPACING_M;
        private static final double Y_MAX_M = LoopLine.SIDING_SPACING_M;
        final String id;
        final String title;
        final double x0;
        final double x1;
        final double left;
        final double top;
        final double width;
        final double height;
        final double sx;
        final double sy;
        final boolean detail;

        Panel(String id, String title, double x0, double x1, double left, double top, double width, double sy,
              boolean detail) {
            this.id = id;
            this.title = title;
            this.x0 = x0;
            this.x1 = x1;
            this.left = left;
            this.top = top;
            this.width = width;
            this.sx = width / (x1 - x0);
            this.sy = sy;
            this.detail = detail;
            this.height = (Y_MAX_M - Y_MIN_M) * sy + (detail ? 80 : 60);
        }

        double px(double x) {
            return left + (x - x0) * sx;
        }

        double py(double y) {
            return top + (detail ? 45 : 32) + (Y_MAX_M - y) * sy;
        }
    }
}
