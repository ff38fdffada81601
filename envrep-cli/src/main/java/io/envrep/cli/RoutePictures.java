package io.envrep.cli;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import io.envrep.core.picture.GridPictures;
import io.envrep.graph.topology.Connection;
import io.envrep.graph.topology.Place;
import io.envrep.graph.topology.TopologicalMap;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.util.List;

/** Pictures of roadmaps and routes over a map: free space, inflation band, roadmap in blue, the path in red. */
final class RoutePictures {

    private RoutePictures() {
    }

    static BufferedImage draw(OccupancyGrid grid, OccupancyGrid freeSpace, TopologicalMap roadmap,
            List<WorldPoint> path) {
        GridGeometry geo = grid.geometry();
        int ppc = GridPictures.defaultPixelsPerCell(geo);
        BufferedImage img = GridPictures.inflated(grid, freeSpace, ppc);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        float width = Math.max(1.5f, ppc * 0.8f) * Math.max(1, Math.max(geo.rows(), geo.cols()) / 800f);
        if (roadmap != null) {
            g.setColor(new Color(40, 90, 200));
            g.setStroke(new BasicStroke(width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            for (Connection c : roadmap.graph().edgeSet()) {
                g.draw(polyline(geo, ppc, c.polyline()));
            }
            int d = Math.round(width * 3);
            for (Place p : roadmap.places()) {
                double[] q = pixel(geo, ppc, p.position());
                g.fillOval((int) Math.round(q[0]) - d / 2, (int) Math.round(q[1]) - d / 2, d, d);
            }
        }
        if (path != null && !path.isEmpty()) {
            g.setColor(new Color(220, 30, 30));
            g.setStroke(new BasicStroke(width * 2, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.draw(polyline(geo, ppc, path));
        }
        g.dispose();
        return img;
    }

    private static Path2D polyline(GridGeometry geo, int ppc, List<WorldPoint> points) {
        Path2D.Double p = new Path2D.Double();
        for (int i = 0; i < points.size(); i++) {
            double[] q = pixel(geo, ppc, points.get(i));
            if (i == 0) {
                p.moveTo(q[0], q[1]);
            } else {
                p.lineTo(q[0], q[1]);
            }
        }
        return p;
    }

    /** World point to image pixel: the image's top row is the map's last row (max y). */
    private static double[] pixel(GridGeometry geo, int ppc, WorldPoint p) {
        double[] g = geo.worldToGrid(p);
        return new double[] {g[0] / geo.resolution() * ppc, (geo.rows() - g[1] / geo.resolution()) * ppc};
    }
}
