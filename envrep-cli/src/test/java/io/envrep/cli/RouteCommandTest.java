package io.envrep.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RouteCommandTest {

    /** A nav2_route-shaped graph: 0 -> 1 (length 5, no cost given) -> 2 (cost 2.5). */
    private static final String GRAPH = "{\"type\": \"FeatureCollection\", \"features\": ["
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 0}, \"geometry\": {\"type\": \"Point\", "
            + "\"coordinates\": [0.0, 0.0]}},"
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 1}, \"geometry\": {\"type\": \"Point\", "
            + "\"coordinates\": [3.0, 4.0]}},"
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 2}, \"geometry\": {\"type\": \"Point\", "
            + "\"coordinates\": [6.0, 0.0]}},"
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 3, \"startid\": 0, \"endid\": 1}, "
            + "\"geometry\": {\"type\": \"MultiLineString\", \"coordinates\": [[[0.0, 0.0], [3.0, 4.0]]]}},"
            + "{\"type\": \"Feature\", \"properties\": {\"id\": 4, \"startid\": 1, \"endid\": 2, "
            + "\"cost\": 2.5, \"overridable\": false}, \"geometry\": {\"type\": \"MultiLineString\", \"coordinates\": "
            + "[[[3.0, 4.0], [6.0, 0.0]]]}}]}";

    @TempDir
    Path dir;

    @Test
    void route_graph_printsPathAndCost_orExits1() throws IOException {
        Path g = dir.resolve("g.geojson");
        Files.writeString(g, GRAPH);
        DemoCommandTest.Result r = DemoCommandTest.run("route", g.toString(), "--from", "0", "--to", "2", "--json");
        assertEquals(0, r.code(), r.err());
        JsonNode j = new ObjectMapper().readTree(r.out());
        assertEquals("[0,1,2]", j.get("path").toString());
        assertEquals(7.5, j.get("cost").asDouble(), 1e-12);
        DemoCommandTest.Result none = DemoCommandTest.run("route", g.toString(), "--from", "2", "--to", "0");
        assertEquals(1, none.code());
        assertEquals("envrep: " + g + ": no route from 2 to 0\n", none.err());
        DemoCommandTest.Result unknown = DemoCommandTest.run("route", g.toString(), "--from", "0", "--to", "42");
        assertEquals(3, unknown.code());
        assertTrue(unknown.err().contains("place id 42 is not in this map"), unknown.err());
        assertEquals(2, DemoCommandTest.run("route", g.toString(), "--from", "x", "--to", "1").code());
        // edge 1 -> 2 costs 2.5 over 5 m: A*'s straight-line heuristic is not admissible, a data error (not exit 1)
        DemoCommandTest.Result astar = DemoCommandTest.run("route", g.toString(), "--from", "0", "--to", "2",
                "--algorithm", "a_star");
        assertEquals(3, astar.code(), astar.err());
        assertTrue(astar.err().startsWith("envrep: " + g + ": --algorithm a_star: A* needs"), astar.err());
        assertTrue(astar.err().contains("use --algorithm dijkstra"), astar.err());
    }

    static final String SANDBOX = "../testdata/maps/tb3_sandbox/tb3_sandbox.yaml";

    @Test
    void roadmapThenRouteOnTheMap_reusesTheRoadmapAndAnswersQueries() throws IOException {
        Path g = dir.resolve("sandbox.geojson");
        Path png = dir.resolve("sandbox.png");
        DemoCommandTest.Result built = DemoCommandTest.run("roadmap", SANDBOX, "--radius", "0.2", "--out", g.toString(),
                "--picture", png.toString(), "--json");
        assertEquals(0, built.code(), built.err());
        JsonNode summary = new ObjectMapper().readTree(built.out());
        assertTrue(summary.get("places").asInt() > 3 && summary.get("connections").asInt() > 3, built.out());
        assertTrue(Files.size(png) > 0);
        DemoCommandTest.Result r = DemoCommandTest.run("route", SANDBOX, "--radius", "0.2", "--roadmap", g.toString(),
                "--from", "-1.5,-0.5", "--to", "1.5,0.5", "--json");
        assertEquals(0, r.code(), r.err());
        JsonNode j = new ObjectMapper().readTree(r.out());
        assertEquals("[-1.5,-0.5]", j.get("path").get(0).toString());
        assertEquals("[1.5,0.5]", j.get("path").get(j.get("path").size() - 1).toString());
        assertTrue(j.get("length").asDouble() >= Math.hypot(3, 1) - 1e-9);
        assertEquals(j.get("length").asDouble(), j.get("cost").asDouble());
        assertTrue(j.get("clearance").asDouble() >= 0.2, r.out());
        for (String key : new String[] {"planning_ms", "start_moved", "goal_moved"}) {
            assertTrue(j.has(key), key);
        }
        DemoCommandTest.Result grid = DemoCommandTest.run("route", SANDBOX, "--radius", "0.2", "--planner", "grid",
                "--from", "-1.5,-0.5", "--to", "1.5,0.5", "--json");
        assertEquals(0, grid.code(), grid.err());
        assertTrue(new ObjectMapper().readTree(grid.out()).get("length").asDouble() >= j.get("length").asDouble()
                * 0.9);

        Path q = dir.resolve("pairs.csv");
        Files.writeString(q, "-1.5,-0.5,1.5,0.5\n# a comment\n1.5,0.5,-1.5,-0.5\n");
        DemoCommandTest.Result many = DemoCommandTest.run("route", SANDBOX, "--radius", "0.2", "--roadmap",
                g.toString(), "--queries", q.toString());
        assertEquals(0, many.code(), many.err());
        String[] lines = many.out().split("\n");
        assertEquals(2, lines.length);
        // the greedy shortcuts are not symmetric: the way back may differ a little, never below the straight line
        double there = new ObjectMapper().readTree(lines[0]).get("length").asDouble();
        double back = new ObjectMapper().readTree(lines[1]).get("length").asDouble();
        assertEquals(j.get("length").asDouble(), there, 1e-12);
        assertTrue(back >= Math.hypot(3, 1) - 1e-9 && Math.abs(back - there) < 0.1 * there, lines[1]);

        // a query with a point outside the map gets an object with its error; the others are still answered
        Files.writeString(q, "-1.5,-0.5,1.5,0.5\n# outside\n-1.5,-0.5,50,0\n1.5,0.5,-1.5,-0.5\n");
        DemoCommandTest.Result some = DemoCommandTest.run("route", SANDBOX, "--radius", "0.2", "--roadmap",
                g.toString(), "--queries", q.toString());
        assertEquals(3, some.code(), some.err());
        assertEquals("envrep: " + q + ": line 3: goal (50.0, 0.0) is outside the map\n", some.err());
        String[] answered = some.out().split("\n");
        assertEquals(3, answered.length, some.out());
        assertEquals(there, new ObjectMapper().readTree(answered[0]).get("length").asDouble());
        JsonNode failed = new ObjectMapper().readTree(answered[1]);
        assertEquals("goal (50.0, 0.0) is outside the map", failed.get("error").asText());
        assertTrue(!failed.get("found").asBoolean() && failed.get("path").isEmpty() && failed.get("length").isNull());
        assertTrue(new ObjectMapper().readTree(answered[2]).get("found").asBoolean());
        assertTrue(!new ObjectMapper().readTree(answered[2]).has("error"));

        Files.writeString(q, "-1.5,-0.5,1.5,0.5\n-1.5,-0.5,1.5\n");
        DemoCommandTest.Result bad = DemoCommandTest.run("route", SANDBOX, "--radius", "0.2", "--queries", q.toString());
        assertEquals(3, bad.code());
        assertTrue(bad.err().contains("line 2: expected x0,y0,x1,y1"), bad.err());
        assertEquals("", bad.out());
        DemoCommandTest.Result outside = DemoCommandTest.run("route", SANDBOX, "--radius", "0.2", "--roadmap",
                g.toString(), "--from", "-1.5,-0.5", "--to", "50,0");
        assertEquals(3, outside.code());
        assertTrue(outside.err().contains("goal (50.0, 0.0) is outside the map"), outside.err());
        assertEquals(2, DemoCommandTest.run("route", SANDBOX, "--from", "0,0", "--to", "1,1").code(),
                "a map needs --radius");
        assertEquals(2, DemoCommandTest.run("roadmap", SANDBOX, "--radius", "0.2", "--out", "x.txt").code());
        // (1e308: twice it, the default --min-dead-end, is not finite, which is the radius's fault)
        for (String[] option : new String[][] {{"--radius", "-1"}, {"--radius", "1e308"}, {"--min-angle", "0"},
            {"--min-dead-end", "-1"}}) {
            java.util.List<String> args = new java.util.ArrayList<>(java.util.List.of("roadmap", SANDBOX, "--out",
                    dir.resolve("r.geojson").toString()));
            args.addAll(java.util.List.of(option));
            if (!option[0].equals("--radius")) {
                args.addAll(java.util.List.of("--radius", "0.2"));
            }
            DemoCommandTest.Result refused = DemoCommandTest.run(args.toArray(new String[0]));
            assertEquals(2, refused.code(), refused.err());
            assertTrue(refused.err().startsWith("envrep: " + option[0] + ": "), refused.err());
        }
    }

    /**
     * Round a pillar of tb3_sandbox the roadmap's cheapest route goes north, and shortening cannot bring it south,
     * where the grid optimum is (1.507 m): the route round the other side is shortened too, and kept (1.684 m; the
     * northern one alone gave 1.962 m, 1.30x the optimum).
     */
    @Test
    void hybridRoute_takesTheShorterSideOfAPillar() throws IOException {
        DemoCommandTest.Result hybrid = DemoCommandTest.run("route", SANDBOX, "--radius", "0.2", "--from",
                "1.775,0.275", "--to", "0.775,-0.325", "--json");
        DemoCommandTest.Result grid = DemoCommandTest.run("route", SANDBOX, "--radius", "0.2", "--planner", "grid",
                "--from", "1.775,0.275", "--to", "0.775,-0.325", "--json");
        assertEquals(0, hybrid.code(), hybrid.err());
        assertEquals(0, grid.code(), grid.err());
        double h = new ObjectMapper().readTree(hybrid.out()).get("length").asDouble();
        double g = new ObjectMapper().readTree(grid.out()).get("length").asDouble();
        assertEquals(1.5071, g, 1e-3);
        assertTrue(h < 1.15 * g, "hybrid " + h + " against the grid's " + g);
    }

    @Test
    void navgrid_writesPathPlannersLayout() throws IOException {
        Path out = dir.resolve("navgrid.json");
        DemoCommandTest.Result r = DemoCommandTest.run("navgrid", SANDBOX, "--radius", "0.2", "--field", "8,4",
                "--out", out.toString());
        assertEquals(0, r.code(), r.err());
        // tb3_sandbox spans -10 to 9.2 m: most of it is outside the field, which is said, not done silently
        assertEquals("envrep: warning: " + SANDBOX + ": the map spans x -10.000 to 9.200 m and y -10.000 to 9.200 m; "
                + "the part outside the PathPlanner field [0, 8.000] x [0, 4.000] m is left out\n", r.err());
        Path csv = dir.resolve("inside.csv");
        Files.writeString(csv, "0,1\n0,0\n");
        DemoCommandTest.Result inside = DemoCommandTest.run("navgrid", csv.toString(), "--resolution", "0.5",
                "--radius", "0.1", "--out", dir.resolve("inside.json").toString());
        assertEquals(0, inside.code(), inside.err());
        assertEquals("", inside.err());
        JsonNode j = new ObjectMapper().readTree(Files.readString(out));
        assertEquals(8.0, j.get("field_size").get("x").asDouble());
        assertEquals(0.2, j.get("nodeSizeMeters").asDouble());
        assertEquals(20, j.get("grid").size());
        assertEquals(40, j.get("grid").get(0).size());
        Path wkt = dir.resolve("box.wkt");
        Files.writeString(wkt, "POLYGON ((1 1, 2 1, 2 2, 1 2, 1 1))");
        Path out2 = dir.resolve("poly.json");
        DemoCommandTest.Result p = DemoCommandTest.run("navgrid", wkt.toString(), "--radius", "0.3", "--field", "4,3",
                "--out", out2.toString());
        assertEquals(0, p.code(), p.err());
        JsonNode grid = new ObjectMapper().readTree(Files.readString(out2)).get("grid");
        assertTrue(grid.get(7).get(7).asBoolean(), "inside the box");
        assertTrue(grid.get(7).get(4).asBoolean(), "x in [0.8, 1.0]: within 0.3 m of the box");
        assertTrue(!grid.get(7).get(2).asBoolean(), "x in [0.4, 0.6]: clear of the box");
        // the node [0.6, 0.8]^2 comes within 0.283 m of the box's corner (1, 1): it is an obstacle (measured from
        // raster cell centres, as before, it was not)
        assertTrue(grid.get(3).get(3).asBoolean(), "0.283 m from the corner");
        assertTrue(!grid.get(2).get(2).asBoolean(), "[0.4, 0.6]^2: 0.566 m from the corner");
        // every node as JTS measures it: an obstacle iff its closed square comes within the radius of the box
        org.locationtech.jts.geom.GeometryFactory f = new org.locationtech.jts.geom.GeometryFactory();
        org.locationtech.jts.geom.Geometry box = f.toGeometry(new org.locationtech.jts.geom.Envelope(1, 2, 1, 2));
        assertEquals(15, grid.size());
        for (int i = 0; i < 15; i++) {
            for (int c = 0; c < 20; c++) {
                double d = box.distance(f.toGeometry(new org.locationtech.jts.geom.Envelope(c * 0.2, (c + 1) * 0.2,
                        i * 0.2, (i + 1) * 0.2)));
                assertEquals(d < 0.3, grid.get(i).get(c).asBoolean(), "node " + i + ", " + c + " at " + d + " m");
            }
        }
        assertEquals("", p.err());
        // no obstacles at all (what an all-free map vectorises to): every node free
        Path none = dir.resolve("none.wkt");
        Files.writeString(none, "POLYGON EMPTY");
        Path out3 = dir.resolve("none.json");
        DemoCommandTest.Result free = DemoCommandTest.run("navgrid", none.toString(), "--radius", "0.3", "--field",
                "1,1", "--out", out3.toString());
        assertEquals(0, free.code(), free.err());
        assertEquals("envrep: warning: " + none + ": no obstacles; every node inside the field is free\n", free.err());
        assertEquals("[[false,false,false,false,false],[false,false,false,false,false],[false,false,false,false,"
                + "false],[false,false,false,false,false],[false,false,false,false,false]]",
                new ObjectMapper().readTree(Files.readString(out3)).get("grid").toString());
        // a field so large that its node counts overflow a long's product is refused, not a negative array size
        IllegalArgumentException tooLarge = org.junit.jupiter.api.Assertions.assertThrows(
                IllegalArgumentException.class, () -> io.envrep.graph.io.PathPlannerNavGrid.of(1e300, 1e300, 0.2,
                        (row, col) -> false));
        assertTrue(tooLarge.getMessage().contains("is too large"), tooLarge.getMessage());
        // a file name near the usual 255-byte limit: the temporary file's name must still fit
        Path longName = dir.resolve("n".repeat(240) + ".json");
        DemoCommandTest.Result named = DemoCommandTest.run("navgrid", wkt.toString(), "--radius", "0.3", "--field",
                "4,3", "--out", longName.toString());
        assertEquals(0, named.code(), named.err());
        assertTrue(Files.isRegularFile(longName));
        // an output that cannot be written: one line naming it, exit 1
        if (Files.isDirectory(Path.of("/proc"))) {
            DemoCommandTest.Result unwritable = DemoCommandTest.run("navgrid", wkt.toString(), "--radius", "0.3",
                    "--field", "4,3", "--out", "/proc/envrep-navgrid.json");
            assertEquals(1, unwritable.code(), unwritable.err());
            assertTrue(unwritable.err().startsWith("envrep: /proc/envrep-navgrid.json: cannot write: ")
                    && unwritable.err().indexOf('\n') == unwritable.err().length() - 1
                    && !unwritable.err().contains("Exception") && !unwritable.err().contains(".tmp"),
                    unwritable.err());
        }
        assertEquals(2, DemoCommandTest.run("navgrid", wkt.toString(), "--radius", "0.3", "--out",
                dir.resolve("p3.json").toString()).code(), "geometry needs --field");
    }

    @Test
    void routeOnAMap_withoutAWay_exits1AndWritesNothing() throws IOException {
        // two rooms split by a wall, as a seed CSV map (1 = occupied)
        StringBuilder csv = new StringBuilder();
        for (int r = 0; r < 20; r++) {
            for (int c = 0; c < 40; c++) {
                csv.append(c > 0 ? "," : "").append(c == 19 || c == 20 ? 1 : 0);
            }
            csv.append('\n');
        }
        Path map = dir.resolve("split.csv");
        Files.writeString(map, csv.toString());
        Path png = dir.resolve("route.png");
        DemoCommandTest.Result r = DemoCommandTest.run("route", map.toString(), "--resolution", "0.05", "--radius",
                "0.05", "--from", "0.3,0.5", "--to", "1.7,0.5", "--picture", png.toString(), "--json");
        assertEquals(1, r.code(), r.err());
        assertTrue(r.err().contains("no route"), r.err());
        assertTrue(!Files.exists(png), "no picture of a route that does not exist");
        assertEquals(2, DemoCommandTest.run("route", map.toString(), "--resolution", "0.05", "--radius", "0.05",
                "--from", "0.3,0.5", "--to", "1.7,0.5", "--algorithm", "a_star").code(), "--algorithm is for graphs");
    }
}
