package io.envrep.cli;

import picocli.CommandLine.Command;

/**
 * The top-level {@code envrep} command: it only dispatches to subcommands.
 */
@Command(name = "envrep", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Environment representations for mobile robots: occupancy grids, distance fields, "
                + "signed distance fields, inflation and costs, geometry, roadmaps and route planning.",
        subcommands = {DemoCommand.class, InfoCommand.class, ConvertCommand.class, SdfCommand.class,
            InflateCommand.class, CostmapCommand.class, ScansCommand.class, RasterizeCommand.class,
            VectorizeCommand.class, RoadmapCommand.class, RouteCommand.class, NavgridCommand.class,
            picocli.CommandLine.HelpCommand.class})
final class EnvrepCommand {
}
