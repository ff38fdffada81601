<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>io.envrep</groupId>
    <artifactId>envrep-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <artifactId>envrep-bom</artifactId>
  <packaging>pom</packaging>
  <name>envrep BOM</name>
  <description>One version for all envrep artifacts: import this in dependencyManagement.</description>
  <dependencyManagement>
    <dependencies>
      <dependency><groupId>io.envrep</groupId><artifactId>envrep-core</artifactId><version>${project.version}</version></dependency>
      <dependency><groupId>io.envrep</groupId><artifactId>envrep-geometry</artifactId><version>${project.version}</version></dependency>
      <dependency><groupId>io.envrep</groupId><artifactId>envrep-graph</artifactId><version>${project.version}</version></dependency>
      <dependency><groupId>io.envrep</groupId><artifactId>envrep-cli</artifactId><version>${project.version}</version></dependency>
    </dependencies>
  </dependencyManagement>
</project>
