// Helper for version-in-include.
#version 3.5;
