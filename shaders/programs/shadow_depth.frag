/*
Shadow map pass, fragment stage: nothing to write but depth.
*/
void main() {}
