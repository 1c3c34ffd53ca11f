#version 450 core
// Depth prepass and shadow maps: depth only, nothing to shade.
void main() {}
